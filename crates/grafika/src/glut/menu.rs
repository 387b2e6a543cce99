//! GLUT's pop-up menus (GLUT 3 §6): menus of entries, each an item with a value or a submenu,
//! one current menu that the editing calls change, and menus attached to mouse buttons. A
//! button with a menu attached no longer reaches the mouse callback; choosing an entry calls
//! the callback of the menu the entry is in with the entry's value, that menu being current
//! meanwhile. In a real window the pop-up itself is not drawn yet: [`Glut::choose_menu_entry`]
//! chooses an entry as a user would (tests, and headless runs, use it).
//!
//! Menu identifiers start at 1; 0 means none. Calls naming a menu, an item or a button that does
//! not exist do nothing, as freeglut's do.

use std::cell::RefCell;
use std::rc::Rc;

use super::Glut;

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
}

fn index(m: &Menu, item: i32) -> Option<usize> {
    let k = usize::try_from(item).ok()?.checked_sub(1)?;
    (k < m.entries.len()).then_some(k)
}

fn entry_mut(m: &mut Menu, item: i32) -> Option<&mut MenuEntry> {
    let k = index(m, item)?;
    m.entries.get_mut(k)
}

impl Glut {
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
                    let Some(callback) = self.menus.menu(id).map(|m| m.callback.clone()) else {
                        return false;
                    };
                    let previous = std::mem::replace(&mut self.menus.current, id);
                    (callback.borrow_mut())(self, value);
                    if self.menus.current == id {
                        self.menus.current = previous;
                    }
                    return true;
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
}
