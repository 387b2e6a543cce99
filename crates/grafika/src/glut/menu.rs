//! GLUT's pop-up menus (GLUT 3 §6): menus of entries, each an item with a value or a submenu,
//! one current menu that the editing calls change, and menus attached to mouse buttons. A
//! button with a menu attached no longer reaches the mouse callback: in a real window pressing
//! it opens the menu's pop-up at the cursor ([`Popup`]; submenus open beside the entry under the
//! cursor) and releasing it over an item chooses that item. Choosing calls the callback of the
//! menu the item is in with the item's value, that menu being current meanwhile.
//! [`Glut::choose_menu_entry`] chooses as a user would, without a window.
//!
//! Menu identifiers start at 1; 0 means none. Calls naming a menu, an item or a button that does
//! not exist do nothing, as freeglut's do.

use std::cell::RefCell;
use std::rc::Rc;

use super::{Glut, GLUT_MENU_IN_USE, GLUT_MENU_NOT_IN_USE};
use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::text::GlutBitmapFont;

/// A menu callback: `f(glut, value)`.
pub type MenuCallback = Rc<RefCell<dyn FnMut(&mut Glut, i32)>>;

/// One entry of a menu.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MenuEntry {
    /// glutAddMenuEntry: a label and the value the callback receives.
    Item {
        /// What the entry says.
        label: String,
        /// What the callback receives.
        value: i32,
    },
    /// glutAddSubMenu: a label and the menu it opens.
    SubMenu {
        /// What the entry says.
        label: String,
        /// The menu it opens.
        menu: i32,
    },
}

struct Menu {
    callback: MenuCallback,
    entries: Vec<MenuEntry>,
}

/// The menus of a GLUT program.
#[derive(Default)]
pub struct Menus {
    menus: Vec<Option<Menu>>,
    current: i32,
    /// The menu attached to the left, middle and right buttons.
    attached: [i32; 3],
    /// The pop-up open in the window, if any.
    popup: Option<Popup>,
}

/// An open pop-up: the chain of open menus (the attached one, then each submenu opened from an
/// entry of the one before), where each is drawn, and the entry under the cursor.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Popup {
    /// The button that opened it.
    pub button: i32,
    /// Each open menu and its box's top-left corner in window pixels (y down, as GLUT's
    /// mouse positions).
    pub levels: Vec<(i32, i32, i32)>,
    /// The entry under the cursor: (level, entry index from 0).
    pub hover: Option<(usize, usize)>,
}

/// The pop-up's font, row height, and padding left and right of a label.
const FONT: GlutBitmapFont = GlutBitmapFont::Helvetica12;
const ROW: i32 = 18;
const PAD: i32 = 10;

impl MenuEntry {
    fn label(&self) -> &str {
        match self {
            MenuEntry::Item { label, .. } | MenuEntry::SubMenu { label, .. } => label,
        }
    }
}

impl std::fmt::Debug for Menus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Menus")
            .field("count", &self.menus.iter().flatten().count())
            .field("current", &self.current)
            .field("attached", &self.attached)
            .finish()
    }
}

impl Menus {
    fn menu(&self, id: i32) -> Option<&Menu> {
        let k = usize::try_from(id).ok()?.checked_sub(1)?;
        self.menus.get(k)?.as_ref()
    }

    fn menu_mut(&mut self, id: i32) -> Option<&mut Menu> {
        let k = usize::try_from(id).ok()?.checked_sub(1)?;
        self.menus.get_mut(k)?.as_mut()
    }

    /// glutCreateMenu: a new, empty, current menu; its identifier.
    pub fn create(&mut self, callback: MenuCallback) -> i32 {
        self.menus.push(Some(Menu {
            callback,
            entries: Vec::new(),
        }));
        self.current = self.menus.len() as i32;
        self.current
    }

    /// glutDestroyMenu: gone, detached; no longer current.
    pub fn destroy(&mut self, id: i32) {
        if let Some(k) = usize::try_from(id).ok().and_then(|k| k.checked_sub(1)) {
            if let Some(slot) = self.menus.get_mut(k) {
                *slot = None;
            }
        }
        if self.current == id {
            self.current = 0;
        }
        if self
            .popup
            .as_ref()
            .is_some_and(|p| p.levels.iter().any(|l| l.0 == id))
        {
            self.popup = None;
        }
        for a in &mut self.attached {
            if *a == id {
                *a = 0;
            }
        }
    }

    /// glutGetMenu: the current menu, 0 for none.
    pub fn current(&self) -> i32 {
        self.current
    }

    /// glutSetMenu.
    pub fn set_current(&mut self, id: i32) {
        if self.menu(id).is_some() {
            self.current = id;
        }
    }

    /// The entries of menu `id`.
    pub fn entries(&self, id: i32) -> &[MenuEntry] {
        self.menu(id).map_or(&[], |m| &m.entries)
    }

    /// glutAddMenuEntry and glutAddSubMenu: an entry at the end of the current menu.
    pub fn add(&mut self, entry: MenuEntry) {
        let current = self.current;
        if let Some(m) = self.menu_mut(current) {
            m.entries.push(entry);
        }
    }

    /// glutChangeToMenuEntry and glutChangeToSubMenu: entry `item` (from 1) of the current
    /// menu replaced.
    pub fn change(&mut self, item: i32, entry: MenuEntry) {
        let current = self.current;
        if let Some(slot) = self.menu_mut(current).and_then(|m| entry_mut(m, item)) {
            *slot = entry;
        }
    }

    /// glutRemoveMenuItem: entry `item` (from 1) of the current menu removed.
    pub fn remove(&mut self, item: i32) {
        let current = self.current;
        if let Some(m) = self.menu_mut(current) {
            if let Some(k) = index(m, item) {
                m.entries.remove(k);
            }
        }
    }

    /// glutAttachMenu: the current menu on `button` (GLUT_LEFT_BUTTON, _MIDDLE_, _RIGHT_).
    pub fn attach(&mut self, button: i32) {
        if let Some(a) = usize::try_from(button)
            .ok()
            .and_then(|b| self.attached.get_mut(b))
        {
            *a = self.current;
        }
    }

    /// glutDetachMenu.
    pub fn detach(&mut self, button: i32) {
        if let Some(a) = usize::try_from(button)
            .ok()
            .and_then(|b| self.attached.get_mut(b))
        {
            *a = 0;
        }
    }

    /// The menu attached to `button`, if any.
    pub fn attached(&self, button: i32) -> Option<i32> {
        let id = *self.attached.get(usize::try_from(button).ok()?)?;
        self.menu(id).map(|_| id)
    }

    /// The open pop-up.
    pub fn popup(&self) -> Option<&Popup> {
        self.popup.as_ref()
    }

    /// The size of menu `id`'s box: the widest label (and a submenu's arrow) plus padding, a
    /// row per entry.
    fn box_size(&self, id: i32) -> (i32, i32) {
        let font = FONT.font();
        let entries = self.entries(id);
        let width = entries
            .iter()
            .map(|e| {
                let arrow = matches!(e, MenuEntry::SubMenu { .. });
                font.length(e.label().as_bytes()) as i32 + if arrow { 12 } else { 0 }
            })
            .max()
            .unwrap_or(0);
        (width + 2 * PAD, ROW * entries.len() as i32)
    }

    /// The entry of the pop-up at window position (x, y): the deepest open menu first.
    fn entry_at(&self, p: &Popup, x: i32, y: i32) -> Option<(usize, usize)> {
        p.levels
            .iter()
            .enumerate()
            .rev()
            .find_map(|(level, &(id, bx, by))| {
                let (w, h) = self.box_size(id);
                (x >= bx && x < bx + w && y >= by && y < by + h)
                    .then(|| (level, ((y - by) / ROW) as usize))
            })
    }

    /// Opens the pop-up of the menu attached to `button` at (x, y); false without one.
    pub fn open_popup(&mut self, button: i32, x: i32, y: i32) -> bool {
        let Some(id) = self.attached(button) else {
            return false;
        };
        self.popup = Some(Popup {
            button,
            levels: vec![(id, x, y)],
            hover: None,
        });
        true
    }

    /// The cursor moved to (x, y) with the pop-up open: the entry under it is highlighted; a
    /// submenu entry opens its submenu beside it, and menus deeper than the entry's close.
    pub fn popup_motion(&mut self, x: i32, y: i32) {
        let Some(mut p) = self.popup.take() else {
            return;
        };
        p.hover = self.entry_at(&p, x, y);
        if let Some((level, k)) = p.hover {
            p.levels.truncate(level + 1);
            let (id, bx, by) = p.levels[level];
            if let Some(MenuEntry::SubMenu { menu, .. }) = self.entries(id).get(k) {
                if self.menu(*menu).is_some() && !p.levels.iter().any(|l| l.0 == *menu) {
                    let (w, _) = self.box_size(id);
                    p.levels.push((*menu, bx + w - 2, by + k as i32 * ROW));
                }
            }
        }
        self.popup = Some(p);
    }

    /// Closes the pop-up; the item under the cursor (menu, value), if the cursor was on one.
    pub fn close_popup(&mut self) -> Option<(i32, i32)> {
        let p = self.popup.take()?;
        let (level, k) = p.hover?;
        let id = p.levels[level].0;
        match self.entries(id).get(k)? {
            MenuEntry::Item { value, .. } => Some((id, *value)),
            MenuEntry::SubMenu { .. } => None,
        }
    }

    /// Draws the open pop-up over `picture` (the window's picture, origin bottom left): light
    /// boxes with dark borders and labels, the entry under the cursor dark with light text.
    pub fn draw_popup(&self, picture: &mut Canvas) {
        let Some(p) = &self.popup else {
            return;
        };
        let height = picture.height() as i32;
        let font = FONT.font();
        let (face, edge, dark, light) = (
            Rgba8::rgb(222, 222, 222),
            Rgba8::rgb(96, 96, 96),
            Rgba8::rgb(48, 80, 160),
            Rgba8::WHITE,
        );
        for (level, &(id, bx, by)) in p.levels.iter().enumerate() {
            let (w, h) = self.box_size(id);
            // Window rows run down from the top; the picture's up from the bottom.
            let mut put = |x: i32, y: i32, c: Rgba8| picture.set(x, height - 1 - y, c);
            for y in by..by + h {
                for x in bx..bx + w {
                    let on_edge = x == bx || y == by || x == bx + w - 1 || y == by + h - 1;
                    let row = ((y - by) / ROW) as usize;
                    let hovered = p.hover == Some((level, row));
                    put(
                        x,
                        y,
                        if on_edge {
                            edge
                        } else if hovered {
                            dark
                        } else {
                            face
                        },
                    );
                }
            }
            for (row, entry) in self.entries(id).iter().enumerate() {
                let ink = if p.hover == Some((level, row)) {
                    light
                } else {
                    Rgba8::BLACK
                };
                // The baseline a few pixels above the row's bottom.
                let baseline = by + (row as i32 + 1) * ROW - 5;
                let mut pen = bx + PAD;
                let arrow_at =
                    matches!(entry, MenuEntry::SubMenu { .. }).then_some(bx + w - PAD - 6);
                for &ch in entry.label().as_bytes() {
                    let g = font.glyph(ch);
                    for gy in 0..g.height {
                        for gx in 0..g.width {
                            if g.bit(gx, gy) {
                                let y = baseline - (gy as i32 - font.yorig as i32);
                                put(pen + gx as i32, y, ink);
                            }
                        }
                    }
                    pen += g.width as i32;
                }
                if let Some(ax) = arrow_at {
                    // A small right-pointing triangle.
                    for i in 0..5 {
                        for j in -i..=i {
                            put(ax + (4 - i), baseline - 4 + j, ink);
                        }
                    }
                }
            }
        }
    }
}

fn index(m: &Menu, item: i32) -> Option<usize> {
    let k = usize::try_from(item).ok()?.checked_sub(1)?;
    (k < m.entries.len()).then_some(k)
}

fn entry_mut(m: &mut Menu, item: i32) -> Option<&mut MenuEntry> {
    let k = index(m, item)?;
    m.entries.get_mut(k)
}

/// A glutMenuStatusFunc callback: `f(glut, status, x, y)`.
pub type MenuStatusCallback = Box<dyn FnMut(&mut Glut, i32, i32, i32)>;

impl Glut {
    /// glutMenuStatusFunc(f(status, x, y)): called with GLUT_MENU_IN_USE when a pop-up opens and
    /// GLUT_MENU_NOT_IN_USE when it closes (before the chosen item's callback), with the
    /// cursor's position. (glutMenuStateFunc is the same without the position.)
    pub fn menu_status_func(&mut self, f: impl FnMut(&mut Glut, i32, i32, i32) + 'static) {
        self.menu_status = Some(Box::new(f));
    }

    /// Unregisters the glutMenuStatusFunc callback.
    pub fn unset_menu_status(&mut self) {
        self.menu_status = None;
    }

    fn menu_status(&mut self, status: i32, x: i32, y: i32) {
        if let Some(mut f) = self.menu_status.take() {
            f(self, status, x, y);
            self.menu_status.get_or_insert(f);
        }
    }

    /// Opens the pop-up of the menu attached to `button` at (x, y), telling the menu-status
    /// callback; false without an attached menu.
    pub fn open_popup(&mut self, button: i32, x: i32, y: i32) -> bool {
        if !self.menus.open_popup(button, x, y) {
            return false;
        }
        self.menu_status(GLUT_MENU_IN_USE, x, y);
        true
    }

    /// Closes the pop-up with the cursor at (x, y), telling the menu-status callback, then
    /// calling the callback of the item the cursor was on, if any.
    pub fn release_popup(&mut self, x: i32, y: i32) {
        if self.menus.popup().is_none() {
            return;
        }
        let chosen = self.menus.close_popup();
        self.menu_status(GLUT_MENU_NOT_IN_USE, x, y);
        if let Some((id, value)) = chosen {
            self.call_menu(id, value);
        }
    }

    /// Calls menu `id`'s callback with `value`, the menu current meanwhile.
    fn call_menu(&mut self, id: i32, value: i32) -> bool {
        let Some(callback) = self.menus.menu(id).map(|m| m.callback.clone()) else {
            return false;
        };
        let previous = std::mem::replace(&mut self.menus.current, id);
        (callback.borrow_mut())(self, value);
        if self.menus.current == id {
            self.menus.current = previous;
        }
        true
    }

    /// The program's menus (glutCreateMenu and the calls that edit menus).
    pub fn menus(&mut self) -> &mut Menus {
        &mut self.menus
    }

    /// glutCreateMenu(f): a new current menu whose entries call `f(glut, value)`.
    pub fn create_menu(&mut self, f: impl FnMut(&mut Glut, i32) + 'static) -> i32 {
        self.menus.create(Rc::new(RefCell::new(f)))
    }

    /// Chooses an entry of the menu attached to `button` as a user would: `path` gives the
    /// entry's position (from 1) in that menu, then in each submenu opened on the way. The
    /// callback of the menu holding the chosen item runs with its value, that menu current
    /// meanwhile. False when there is no such menu or item.
    pub fn choose_menu_entry(&mut self, button: i32, path: &[i32]) -> bool {
        let Some(mut id) = self.menus.attached(button) else {
            return false;
        };
        for (depth, &item) in path.iter().enumerate() {
            let Some(entry) = self
                .menus
                .menu(id)
                .and_then(|m| index(m, item).map(|k| m.entries[k].clone()))
            else {
                return false;
            };
            match entry {
                MenuEntry::SubMenu { menu, .. } if depth + 1 < path.len() => id = menu,
                MenuEntry::Item { value, .. } if depth + 1 == path.len() => {
                    return self.call_menu(id, value);
                }
                _ => return false,
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glut::{GLUT_DOWN, GLUT_LEFT_BUTTON, GLUT_RGB, GLUT_RIGHT_BUTTON, GLUT_SINGLE};

    #[test]
    fn menus_are_made_edited_attached_and_chosen() {
        let mut g = Glut::offscreen("menus", GLUT_SINGLE | GLUT_RGB, 8, 8).unwrap();
        let chosen = Rc::new(RefCell::new(Vec::new()));
        let log = chosen.clone();
        let sub = g.create_menu(move |g, v| log.borrow_mut().push((g.menus().current(), v)));
        g.menus().add(MenuEntry::Item {
            label: "red".into(),
            value: 10,
        });
        let log = chosen.clone();
        let main = g.create_menu(move |g, v| log.borrow_mut().push((g.menus().current(), v)));
        assert_eq!((sub, main, g.menus().current()), (1, 2, 2));
        for (label, value) in [("one", 1), ("two", 2), ("three", 3)] {
            g.menus().add(MenuEntry::Item {
                label: label.into(),
                value,
            });
        }
        g.menus().add(MenuEntry::SubMenu {
            label: "colour".into(),
            menu: sub,
        });
        g.menus().remove(2);
        g.menus().change(
            1,
            MenuEntry::Item {
                label: "uno".into(),
                value: 11,
            },
        );
        g.menus().remove(9); // no such item: nothing
        assert_eq!(g.menus().entries(main).len(), 3);
        // Nothing attached yet.
        assert!(!g.choose_menu_entry(GLUT_RIGHT_BUTTON, &[1]));
        g.menus().attach(GLUT_RIGHT_BUTTON);
        assert!(g.choose_menu_entry(GLUT_RIGHT_BUTTON, &[1]));
        assert!(g.choose_menu_entry(GLUT_RIGHT_BUTTON, &[2]));
        assert!(g.choose_menu_entry(GLUT_RIGHT_BUTTON, &[3, 1]));
        assert!(!g.choose_menu_entry(GLUT_RIGHT_BUTTON, &[3])); // a submenu is no item
        assert!(!g.choose_menu_entry(GLUT_RIGHT_BUTTON, &[4]));
        assert_eq!(*chosen.borrow(), [(main, 11), (main, 3), (sub, 10)]);
        assert_eq!(g.menus().current(), main);
        // An attached button does not reach the mouse callback; a detached one does again.
        let clicks = Rc::new(RefCell::new(0));
        let c = clicks.clone();
        g.mouse_func(move |_, _, _, _, _| *c.borrow_mut() += 1);
        g.mouse_button(GLUT_RIGHT_BUTTON, GLUT_DOWN, 1, 1);
        g.mouse_button(GLUT_LEFT_BUTTON, GLUT_DOWN, 1, 1);
        assert_eq!(*clicks.borrow(), 1);
        g.menus().detach(GLUT_RIGHT_BUTTON);
        g.mouse_button(GLUT_RIGHT_BUTTON, GLUT_DOWN, 1, 1);
        assert_eq!(*clicks.borrow(), 2);
        // Destroyed menus are gone, and bad identifiers do nothing.
        g.menus().attach(GLUT_RIGHT_BUTTON);
        g.menus().destroy(main);
        assert_eq!(g.menus().current(), 0);
        assert!(!g.choose_menu_entry(GLUT_RIGHT_BUTTON, &[1]));
        g.menus().set_current(77);
        g.menus().attach(99);
        g.menus().add(MenuEntry::Item {
            label: "x".into(),
            value: 0,
        });
        assert_eq!(g.menus().current(), 0);
    }

    #[test]
    fn the_pop_up_opens_highlights_opens_submenus_draws_and_chooses() {
        let mut g = Glut::offscreen("popup", GLUT_SINGLE | GLUT_RGB, 200, 150).unwrap();
        let chosen = Rc::new(RefCell::new(Vec::new()));
        let log = chosen.clone();
        let sub = g.create_menu(move |_, v| log.borrow_mut().push(v));
        g.menus().add(MenuEntry::Item {
            label: "Red".into(),
            value: 7,
        });
        let log = chosen.clone();
        g.create_menu(move |_, v| log.borrow_mut().push(v));
        g.menus().add(MenuEntry::Item {
            label: "Quit".into(),
            value: 1,
        });
        g.menus().add(MenuEntry::SubMenu {
            label: "Colour".into(),
            menu: sub,
        });
        g.menus().attach(GLUT_RIGHT_BUTTON);
        assert!(!g.menus().open_popup(GLUT_LEFT_BUTTON, 10, 10)); // nothing attached there
        assert!(g.menus().open_popup(GLUT_RIGHT_BUTTON, 20, 30));
        // Over the first row: highlighted; drawn dark there, light on the second row.
        g.menus().popup_motion(25, 35);
        assert_eq!(g.menus().popup().unwrap().hover, Some((0, 0)));
        let mut picture = Canvas::filled(200, 150, Rgba8::BLACK).unwrap();
        g.menus().draw_popup(&mut picture);
        let at = |c: &Canvas, x: i32, y: i32| c.get(x, 149 - y).unwrap();
        assert_eq!(at(&picture, 21, 31), Rgba8::rgb(48, 80, 160));
        assert_eq!(at(&picture, 21, 31 + ROW), Rgba8::rgb(222, 222, 222));
        assert_eq!(at(&picture, 19, 31), Rgba8::BLACK); // outside the box
                                                        // Some label ink in each row.
        let ink = |c: &Canvas, row: i32, colour: Rgba8| {
            (30..60).any(|x| (row * ROW + 32..row * ROW + 46).any(|y| at(c, x, y) == colour))
        };
        assert!(ink(&picture, 0, Rgba8::WHITE) && ink(&picture, 1, Rgba8::BLACK));
        // Over the submenu entry: the submenu opens beside it; choose its item.
        g.menus().popup_motion(25, 30 + ROW + 5);
        let levels = g.menus().popup().unwrap().levels.clone();
        assert_eq!(levels.len(), 2);
        let (_, sx, sy) = levels[1];
        assert!(sx > 20 && sy == 30 + ROW);
        g.menus().popup_motion(sx + 5, sy + 5);
        assert_eq!(g.menus().popup().unwrap().hover, Some((1, 0)));
        g.release_popup(sx + 5, sy + 5);
        assert!(g.menus().popup().is_none());
        assert_eq!(*chosen.borrow(), [7]);
        // Released over nothing: nothing chosen; the status callback hears both ends.
        let statuses = Rc::new(RefCell::new(Vec::new()));
        let log = statuses.clone();
        g.menu_status_func(move |_, s, x, y| log.borrow_mut().push((s, x, y)));
        assert!(g.open_popup(GLUT_RIGHT_BUTTON, 20, 30));
        g.menus().popup_motion(190, 140);
        g.release_popup(190, 140);
        assert_eq!(*chosen.borrow(), [7]);
        assert_eq!(
            *statuses.borrow(),
            [(GLUT_MENU_IN_USE, 20, 30), (GLUT_MENU_NOT_IN_USE, 190, 140)]
        );
    }
}
