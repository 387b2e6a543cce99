//! GLUT's constants (freeglut_std.h and freeglut_ext.h values): display-mode bits, glutGet,
//! glutDeviceGet, glutLayerGet and glutGameModeGet queries, keys, buttons, states.

/// glutInitDisplayMode bits.
pub const GLUT_RGB: u32 = 0;
/// GLUT_RGBA (the same as GLUT_RGB).
pub const GLUT_RGBA: u32 = 0;
/// A destination alpha channel: without it the window has none, and the PNG written headless is
/// opaque whatever alpha the clear colour and fragments had.
pub const GLUT_ALPHA: u32 = 8;
/// Single buffering (the default).
pub const GLUT_SINGLE: u32 = 0;
/// Double buffering: frames are presented by glutSwapBuffers.
pub const GLUT_DOUBLE: u32 = 2;
/// A depth buffer.
pub const GLUT_DEPTH: u32 = 16;
/// A stencil buffer (8 bits).
pub const GLUT_STENCIL: u32 = 32;
/// An accumulation buffer (16 bits a component; every window has one, made at its first use).
pub const GLUT_ACCUM: u32 = 4;
/// glutGet: the window's position.
pub const GLUT_WINDOW_X: u32 = 100;
/// glutGet: the window's position.
pub const GLUT_WINDOW_Y: u32 = 101;
/// glutGet: bits per pixel of the colour buffer.
pub const GLUT_WINDOW_BUFFER_SIZE: u32 = 104;
/// glutGet: stencil bits.
pub const GLUT_WINDOW_STENCIL_SIZE: u32 = 105;
/// glutGet: depth bits.
pub const GLUT_WINDOW_DEPTH_SIZE: u32 = 106;
/// glutGet: accumulation-buffer bits of red, green, blue and alpha.
pub const GLUT_WINDOW_ACCUM_RED_SIZE: u32 = 0x6F;
/// glutGet: accumulation green bits.
pub const GLUT_WINDOW_ACCUM_GREEN_SIZE: u32 = 0x70;
/// glutGet: accumulation blue bits.
pub const GLUT_WINDOW_ACCUM_BLUE_SIZE: u32 = 0x71;
/// glutGet: accumulation alpha bits.
pub const GLUT_WINDOW_ACCUM_ALPHA_SIZE: u32 = 0x72;
/// glutGet: red bits.
pub const GLUT_WINDOW_RED_SIZE: u32 = 107;
/// glutGet: green bits.
pub const GLUT_WINDOW_GREEN_SIZE: u32 = 108;
/// glutGet: blue bits.
pub const GLUT_WINDOW_BLUE_SIZE: u32 = 109;
/// glutGet: alpha bits.
pub const GLUT_WINDOW_ALPHA_SIZE: u32 = 110;
/// glutGet: whether the window is double-buffered.
pub const GLUT_WINDOW_DOUBLEBUFFER: u32 = 115;
/// glutGet: whether the window is RGBA.
pub const GLUT_WINDOW_RGBA: u32 = 116;
/// glutGet: the screen's size.
pub const GLUT_SCREEN_WIDTH: u32 = 200;
/// glutGet: the screen's size.
pub const GLUT_SCREEN_HEIGHT: u32 = 201;
/// glutGet: glutInitWindowPosition's x.
pub const GLUT_INIT_WINDOW_X: u32 = 500;
/// glutGet: glutInitWindowPosition's y.
pub const GLUT_INIT_WINDOW_Y: u32 = 501;
/// glutGet: glutInitWindowSize's width.
pub const GLUT_INIT_WINDOW_WIDTH: u32 = 502;
/// glutGet: glutInitWindowSize's height.
pub const GLUT_INIT_WINDOW_HEIGHT: u32 = 503;
/// glutGet: glutInitDisplayMode's mode.
pub const GLUT_INIT_DISPLAY_MODE: u32 = 504;
/// glutGet: whether the display mode can be had (always, here).
pub const GLUT_DISPLAY_MODE_POSSIBLE: u32 = 400;
/// Special keys (glutSpecialFunc).
pub const GLUT_KEY_F1: i32 = 1;
/// F2.
pub const GLUT_KEY_F2: i32 = 2;
/// F3.
pub const GLUT_KEY_F3: i32 = 3;
/// F4.
pub const GLUT_KEY_F4: i32 = 4;
/// F5.
pub const GLUT_KEY_F5: i32 = 5;
/// F6.
pub const GLUT_KEY_F6: i32 = 6;
/// F7.
pub const GLUT_KEY_F7: i32 = 7;
/// F8.
pub const GLUT_KEY_F8: i32 = 8;
/// F9.
pub const GLUT_KEY_F9: i32 = 9;
/// F10.
pub const GLUT_KEY_F10: i32 = 10;
/// F11.
pub const GLUT_KEY_F11: i32 = 11;
/// F12.
pub const GLUT_KEY_F12: i32 = 12;
/// Arrow left.
pub const GLUT_KEY_LEFT: i32 = 100;
/// Arrow up.
pub const GLUT_KEY_UP: i32 = 101;
/// Arrow right.
pub const GLUT_KEY_RIGHT: i32 = 102;
/// Arrow down.
pub const GLUT_KEY_DOWN: i32 = 103;
/// Page up.
pub const GLUT_KEY_PAGE_UP: i32 = 104;
/// Page down.
pub const GLUT_KEY_PAGE_DOWN: i32 = 105;
/// Home.
pub const GLUT_KEY_HOME: i32 = 106;
/// End.
pub const GLUT_KEY_END: i32 = 107;
/// Insert.
pub const GLUT_KEY_INSERT: i32 = 108;
/// Mouse buttons (glutMouseFunc); the wheel is buttons 3 (up) and 4 (down), as in freeglut.
pub const GLUT_LEFT_BUTTON: i32 = 0;
/// The middle button.
pub const GLUT_MIDDLE_BUTTON: i32 = 1;
/// The right button.
pub const GLUT_RIGHT_BUTTON: i32 = 2;
/// A button went down.
pub const GLUT_DOWN: i32 = 0;
/// A button went up.
pub const GLUT_UP: i32 = 1;
/// glutGet: milliseconds since glutInit (virtual time when headless).
pub const GLUT_ELAPSED_TIME: u32 = 700;
/// glutGet: the window's width.
pub const GLUT_WINDOW_WIDTH: u32 = 102;
/// glutGet: the window's height.
pub const GLUT_WINDOW_HEIGHT: u32 = 103;
/// freeglut's glutSetOption/glutGet: what closing the window (or glutLeaveMainLoop) does.
pub const GLUT_ACTION_ON_WINDOW_CLOSE: u32 = 0x01F9;
/// GLUT_ACTION_ON_WINDOW_CLOSE: the program exits with status 0 (the default).
pub const GLUT_ACTION_EXIT: i32 = 0;
/// GLUT_ACTION_ON_WINDOW_CLOSE: glutMainLoop returns.
pub const GLUT_ACTION_GLUTMAINLOOP_RETURNS: i32 = 1;
/// GLUT_ACTION_ON_WINDOW_CLOSE: glutMainLoop returns (one window, so the same here).
pub const GLUT_ACTION_CONTINUE_EXECUTION: i32 = 2;
/// glutMenuStatusFunc's status: a pop-up opened.
pub const GLUT_MENU_IN_USE: i32 = 1;
/// glutMenuStatusFunc's status: the pop-up closed.
pub const GLUT_MENU_NOT_IN_USE: i32 = 0;
/// glutEntryFunc's states: left.
pub const GLUT_LEFT: i32 = 0x0000;
/// glutEntryFunc's states: entered.
pub const GLUT_ENTERED: i32 = 0x0001;
/// glutVisibilityFunc's and glutWindowStatusFunc's states: not visible.
pub const GLUT_NOT_VISIBLE: i32 = 0x0000;
/// glutVisibilityFunc's and glutWindowStatusFunc's states: hidden.
pub const GLUT_HIDDEN: i32 = 0x0000;
/// glutVisibilityFunc's and glutWindowStatusFunc's states: visible.
pub const GLUT_VISIBLE: i32 = 0x0001;
/// glutVisibilityFunc's and glutWindowStatusFunc's states: fully retained.
pub const GLUT_FULLY_RETAINED: i32 = 0x0001;
/// glutVisibilityFunc's and glutWindowStatusFunc's states: partially retained.
pub const GLUT_PARTIALLY_RETAINED: i32 = 0x0002;
/// glutVisibilityFunc's and glutWindowStatusFunc's states: fully covered.
pub const GLUT_FULLY_COVERED: i32 = 0x0003;
/// glutGet: the cursor: window cursor.
pub const GLUT_WINDOW_CURSOR: u32 = 0x007A;
/// glutDeviceGet's queries: has keyboard.
pub const GLUT_HAS_KEYBOARD: u32 = 0x0258;
/// glutDeviceGet's queries: has mouse.
pub const GLUT_HAS_MOUSE: u32 = 0x0259;
/// glutDeviceGet's queries: has spaceball.
pub const GLUT_HAS_SPACEBALL: u32 = 0x025A;
/// glutDeviceGet's queries: has dial and button box.
pub const GLUT_HAS_DIAL_AND_BUTTON_BOX: u32 = 0x025B;
/// glutDeviceGet's queries: has tablet.
pub const GLUT_HAS_TABLET: u32 = 0x025C;
/// glutDeviceGet's queries: num mouse buttons.
pub const GLUT_NUM_MOUSE_BUTTONS: u32 = 0x025D;
/// glutDeviceGet's queries: num spaceball buttons.
pub const GLUT_NUM_SPACEBALL_BUTTONS: u32 = 0x025E;
/// glutDeviceGet's queries: num button box buttons.
pub const GLUT_NUM_BUTTON_BOX_BUTTONS: u32 = 0x025F;
/// glutDeviceGet's queries: num dials.
pub const GLUT_NUM_DIALS: u32 = 0x0260;
/// glutDeviceGet's queries: num tablet buttons.
pub const GLUT_NUM_TABLET_BUTTONS: u32 = 0x0261;
/// glutDeviceGet's queries: device ignore key repeat.
pub const GLUT_DEVICE_IGNORE_KEY_REPEAT: u32 = 0x0262;
/// glutDeviceGet's queries: device key repeat.
pub const GLUT_DEVICE_KEY_REPEAT: u32 = 0x0263;
/// glutDeviceGet's queries: has joystick.
pub const GLUT_HAS_JOYSTICK: u32 = 0x0264;
/// glutDeviceGet's queries: owns joystick.
pub const GLUT_OWNS_JOYSTICK: u32 = 0x0265;
/// glutDeviceGet's queries: joystick buttons.
pub const GLUT_JOYSTICK_BUTTONS: u32 = 0x0266;
/// glutDeviceGet's queries: joystick axes.
pub const GLUT_JOYSTICK_AXES: u32 = 0x0267;
/// glutDeviceGet's queries: joystick poll rate.
pub const GLUT_JOYSTICK_POLL_RATE: u32 = 0x0268;
/// glutLayerGet's queries: overlay possible.
pub const GLUT_OVERLAY_POSSIBLE: u32 = 0x0320;
/// glutLayerGet's queries: layer in use.
pub const GLUT_LAYER_IN_USE: u32 = 0x0321;
/// glutLayerGet's queries: has overlay.
pub const GLUT_HAS_OVERLAY: u32 = 0x0322;
/// glutLayerGet's queries: transparent index.
pub const GLUT_TRANSPARENT_INDEX: u32 = 0x0323;
/// glutLayerGet's queries: normal damaged.
pub const GLUT_NORMAL_DAMAGED: u32 = 0x0324;
/// glutLayerGet's queries: overlay damaged.
pub const GLUT_OVERLAY_DAMAGED: u32 = 0x0325;
/// glutVideoResizeGet's queries: video resize possible.
pub const GLUT_VIDEO_RESIZE_POSSIBLE: u32 = 0x0384;
/// glutVideoResizeGet's queries: video resize in use.
pub const GLUT_VIDEO_RESIZE_IN_USE: u32 = 0x0385;
/// glutVideoResizeGet's queries: video resize x delta.
pub const GLUT_VIDEO_RESIZE_X_DELTA: u32 = 0x0386;
/// glutVideoResizeGet's queries: video resize y delta.
pub const GLUT_VIDEO_RESIZE_Y_DELTA: u32 = 0x0387;
/// glutVideoResizeGet's queries: video resize width delta.
pub const GLUT_VIDEO_RESIZE_WIDTH_DELTA: u32 = 0x0388;
/// glutVideoResizeGet's queries: video resize height delta.
pub const GLUT_VIDEO_RESIZE_HEIGHT_DELTA: u32 = 0x0389;
/// glutVideoResizeGet's queries: video resize x.
pub const GLUT_VIDEO_RESIZE_X: u32 = 0x038A;
/// glutVideoResizeGet's queries: video resize y.
pub const GLUT_VIDEO_RESIZE_Y: u32 = 0x038B;
/// glutVideoResizeGet's queries: video resize width.
pub const GLUT_VIDEO_RESIZE_WIDTH: u32 = 0x038C;
/// glutVideoResizeGet's queries: video resize height.
pub const GLUT_VIDEO_RESIZE_HEIGHT: u32 = 0x038D;
/// The layers (glutUseLayer): normal.
pub const GLUT_NORMAL: u32 = 0x0000;
/// The layers (glutUseLayer): overlay.
pub const GLUT_OVERLAY: u32 = 0x0001;
/// glutGetModifiers' bits: active shift.
pub const GLUT_ACTIVE_SHIFT: i32 = 0x0001;
/// glutGetModifiers' bits: active ctrl.
pub const GLUT_ACTIVE_CTRL: i32 = 0x0002;
/// glutGetModifiers' bits: active alt.
pub const GLUT_ACTIVE_ALT: i32 = 0x0004;
/// glutGetModifiers' bits: active super.
pub const GLUT_ACTIVE_SUPER: i32 = 0x0008;
/// glutSetCursor's cursors: cursor right arrow.
pub const GLUT_CURSOR_RIGHT_ARROW: i32 = 0x0000;
/// glutSetCursor's cursors: cursor left arrow.
pub const GLUT_CURSOR_LEFT_ARROW: i32 = 0x0001;
/// glutSetCursor's cursors: cursor info.
pub const GLUT_CURSOR_INFO: i32 = 0x0002;
/// glutSetCursor's cursors: cursor destroy.
pub const GLUT_CURSOR_DESTROY: i32 = 0x0003;
/// glutSetCursor's cursors: cursor help.
pub const GLUT_CURSOR_HELP: i32 = 0x0004;
/// glutSetCursor's cursors: cursor cycle.
pub const GLUT_CURSOR_CYCLE: i32 = 0x0005;
/// glutSetCursor's cursors: cursor spray.
pub const GLUT_CURSOR_SPRAY: i32 = 0x0006;
/// glutSetCursor's cursors: cursor wait.
pub const GLUT_CURSOR_WAIT: i32 = 0x0007;
/// glutSetCursor's cursors: cursor text.
pub const GLUT_CURSOR_TEXT: i32 = 0x0008;
/// glutSetCursor's cursors: cursor crosshair.
pub const GLUT_CURSOR_CROSSHAIR: i32 = 0x0009;
/// glutSetCursor's cursors: cursor up down.
pub const GLUT_CURSOR_UP_DOWN: i32 = 0x000A;
/// glutSetCursor's cursors: cursor left right.
pub const GLUT_CURSOR_LEFT_RIGHT: i32 = 0x000B;
/// glutSetCursor's cursors: cursor top side.
pub const GLUT_CURSOR_TOP_SIDE: i32 = 0x000C;
/// glutSetCursor's cursors: cursor bottom side.
pub const GLUT_CURSOR_BOTTOM_SIDE: i32 = 0x000D;
/// glutSetCursor's cursors: cursor left side.
pub const GLUT_CURSOR_LEFT_SIDE: i32 = 0x000E;
/// glutSetCursor's cursors: cursor right side.
pub const GLUT_CURSOR_RIGHT_SIDE: i32 = 0x000F;
/// glutSetCursor's cursors: cursor top left corner.
pub const GLUT_CURSOR_TOP_LEFT_CORNER: i32 = 0x0010;
/// glutSetCursor's cursors: cursor top right corner.
pub const GLUT_CURSOR_TOP_RIGHT_CORNER: i32 = 0x0011;
/// glutSetCursor's cursors: cursor bottom right corner.
pub const GLUT_CURSOR_BOTTOM_RIGHT_CORNER: i32 = 0x0012;
/// glutSetCursor's cursors: cursor bottom left corner.
pub const GLUT_CURSOR_BOTTOM_LEFT_CORNER: i32 = 0x0013;
/// glutSetCursor's cursors: cursor inherit.
pub const GLUT_CURSOR_INHERIT: i32 = 0x0064;
/// glutSetCursor's cursors: cursor none.
pub const GLUT_CURSOR_NONE: i32 = 0x0065;
/// glutSetCursor's cursors: cursor full crosshair.
pub const GLUT_CURSOR_FULL_CROSSHAIR: i32 = 0x0066;
/// glutSetKeyRepeat's modes: key repeat off.
pub const GLUT_KEY_REPEAT_OFF: i32 = 0x0000;
/// glutSetKeyRepeat's modes: key repeat on.
pub const GLUT_KEY_REPEAT_ON: i32 = 0x0001;
/// glutSetKeyRepeat's modes: key repeat default.
pub const GLUT_KEY_REPEAT_DEFAULT: i32 = 0x0002;
/// glutGameModeGet's queries: game mode active.
pub const GLUT_GAME_MODE_ACTIVE: u32 = 0x0000;
/// glutGameModeGet's queries: game mode possible.
pub const GLUT_GAME_MODE_POSSIBLE: u32 = 0x0001;
/// glutGameModeGet's queries: game mode width.
pub const GLUT_GAME_MODE_WIDTH: u32 = 0x0002;
/// glutGameModeGet's queries: game mode height.
pub const GLUT_GAME_MODE_HEIGHT: u32 = 0x0003;
/// glutGameModeGet's queries: game mode pixel depth.
pub const GLUT_GAME_MODE_PIXEL_DEPTH: u32 = 0x0004;
/// glutGameModeGet's queries: game mode refresh rate.
pub const GLUT_GAME_MODE_REFRESH_RATE: u32 = 0x0005;
/// glutGameModeGet's queries: game mode display changed.
pub const GLUT_GAME_MODE_DISPLAY_CHANGED: u32 = 0x0006;
