//! Display lists (OpenGL 1.5 §5.4): names, compiling, calling. A list is the ops recorded while
//! it was compiled ([`Context::call`] records every listable op), replayed by glCallList.

use crate::gl::consts as gl;
use crate::gl::{Compiling, Context, Op};

/// glCallList(list): nesting is bounded (GL_MAX_LIST_NESTING is at least 64); an unknown list
/// does nothing.
pub(super) fn call_list(c: &mut Context, list: u32) {
    if c.list_depth >= 64 {
        return;
    }
    if let Some(ops) = c.lists.get(&list).cloned() {
        c.list_depth += 1;
        for op in ops {
            c.execute(op);
        }
        c.list_depth -= 1;
    }
}

/// glCallLists: each name plus the list base, in order.
pub(super) fn call_lists(c: &mut Context, lists: Vec<u32>) {
    for name in lists {
        c.execute(Op::CallList {
            list: name.wrapping_add(c.list_base),
        });
    }
}

/// glListBase(base).
pub(super) fn list_base(c: &mut Context, base: u32) {
    c.list_base = base;
}

impl Context {
    /// glGenLists(range): the first of `range` fresh list names (0 for range 0 or no space).
    pub fn gen_lists(&mut self, range: i32) -> u32 {
        if self.begin.is_some() {
            self.set_error(gl::INVALID_OPERATION);
            return 0;
        }
        if range < 0 {
            self.set_error(gl::INVALID_VALUE);
            return 0;
        }
        let Some(end) = self.next_list.checked_add(range as u32) else {
            self.set_error(gl::OUT_OF_MEMORY);
            return 0;
        };
        if range == 0 {
            return 0;
        }
        let first = self.next_list;
        for l in first..end {
            self.lists.insert(l, Vec::new());
        }
        self.next_list = end;
        first
    }

    /// glNewList(list, mode).
    pub fn new_list(&mut self, list: u32, mode: u32) {
        if self.begin.is_some() || self.compiling.is_some() {
            return self.set_error(gl::INVALID_OPERATION);
        }
        if list == 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        let execute = match mode {
            gl::COMPILE => false,
            gl::COMPILE_AND_EXECUTE => true,
            _ => return self.set_error(gl::INVALID_ENUM),
        };
        self.compiling = Some(Compiling {
            list,
            execute,
            ops: Vec::new(),
        });
    }

    /// glEndList().
    pub fn end_list(&mut self) {
        match (self.begin, self.compiling.take()) {
            (None, Some(c)) => {
                self.lists.insert(c.list, c.ops);
                self.next_list = self.next_list.max(c.list.saturating_add(1));
            }
            (_, c) => {
                self.compiling = c;
                self.set_error(gl::INVALID_OPERATION);
            }
        }
    }

    /// glDeleteLists(list, range).
    pub fn delete_lists(&mut self, list: u32, range: i32) {
        if range < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        for l in list..list.saturating_add(range as u32) {
            self.lists.remove(&l);
        }
    }

    /// glIsList(list).
    pub fn is_list(&self, list: u32) -> bool {
        self.lists.contains_key(&list)
    }
}
