//! Events files: the scripted input of `grafika view --events`.

use crate::error::Result;
use crate::glut::{self, Event};

use super::invalid;

/// The events of an events file: one a line — `click X Y`, `drag X0 Y0 X1 Y1` (left button:
/// orbit), `pan X0 Y0 X1 Y1` (middle button), `wheel N` (N steps, negative away), `key NAME`
/// (a character, or Left, Right, Up, Down, PageUp, PageDown, Home, End, Escape, Space, F1–F12);
/// blank lines and `#` comments are skipped. Positions are window pixels from the top left and
/// must lie in the `width × height` window. An unreadable line is an error naming it.
pub fn parse_events(text: &str, source: &str, width: u32, height: u32) -> Result<Vec<Event>> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let bad = |why: &str| {
            invalid(
                "events",
                format!("{source}:{}: {why}: \"{line}\" (one of: click X Y, drag X0 Y0 X1 Y1, pan X0 Y0 X1 Y1, wheel N, key NAME)", n + 1),
            )
        };
        let words: Vec<&str> = line.split_whitespace().collect();
        let numbers = |k: usize| -> Result<Vec<i32>> {
            if words.len() != k + 1 {
                return Err(bad(&format!("{} takes {k} numbers", words[0])));
            }
            words[1..]
                .iter()
                .map(|w| {
                    w.parse::<i32>()
                        .map_err(|_| bad(&format!("\"{w}\" is not a whole number")))
                })
                .collect()
        };
        let inside = |x: i32, y: i32| -> Result<()> {
            if x < 0 || y < 0 || x >= width as i32 || y >= height as i32 {
                return Err(bad(&format!(
                    "({x}, {y}) is outside the {width} × {height} window"
                )));
            }
            Ok(())
        };
        let button = |b: i32, state: i32, x: i32, y: i32| Event::Mouse {
            button: b,
            state,
            x,
            y,
        };
        match words[0] {
            "click" => {
                let p = numbers(2)?;
                inside(p[0], p[1])?;
                out.push(button(glut::GLUT_LEFT_BUTTON, glut::GLUT_DOWN, p[0], p[1]));
                out.push(button(glut::GLUT_LEFT_BUTTON, glut::GLUT_UP, p[0], p[1]));
            }
            "drag" | "pan" => {
                let p = numbers(4)?;
                inside(p[0], p[1])?;
                inside(p[2], p[3])?;
                let b = if words[0] == "drag" {
                    glut::GLUT_LEFT_BUTTON
                } else {
                    glut::GLUT_MIDDLE_BUTTON
                };
                out.push(button(b, glut::GLUT_DOWN, p[0], p[1]));
                // The way there in steps of at most 8 pixels, as a pointer moves.
                let steps = ((p[2] - p[0]).abs().max((p[3] - p[1]).abs()) / 8).max(1);
                for s in 1..=steps {
                    out.push(Event::Motion {
                        dragging: true,
                        x: p[0] + (p[2] - p[0]) * s / steps,
                        y: p[1] + (p[3] - p[1]) * s / steps,
                    });
                }
                out.push(button(b, glut::GLUT_UP, p[2], p[3]));
            }
            "wheel" => {
                let p = numbers(1)?;
                if p[0].abs() > 100 {
                    return Err(bad("at most 100 steps"));
                }
                let (x, y) = (width as i32 / 2, height as i32 / 2);
                for _ in 0..p[0].unsigned_abs() {
                    out.push(Event::Wheel {
                        direction: p[0].signum(),
                        x,
                        y,
                    });
                }
            }
            "key" => {
                if words.len() != 2 {
                    return Err(bad("key takes one name"));
                }
                let (x, y) = (width as i32 / 2, height as i32 / 2);
                out.push(key_event(words[1], x, y).ok_or_else(|| bad("unknown key"))?);
            }
            _ => return Err(bad("unknown event")),
        }
    }
    Ok(out)
}

/// The event of key `name` at (x, y).
fn key_event(name: &str, x: i32, y: i32) -> Option<Event> {
    let special = |key| Some(Event::Special { key, x, y });
    let ascii = |key| Some(Event::Key { key, x, y });
    match name {
        "Left" => special(glut::GLUT_KEY_LEFT),
        "Right" => special(glut::GLUT_KEY_RIGHT),
        "Up" => special(glut::GLUT_KEY_UP),
        "Down" => special(glut::GLUT_KEY_DOWN),
        "PageUp" => special(glut::GLUT_KEY_PAGE_UP),
        "PageDown" => special(glut::GLUT_KEY_PAGE_DOWN),
        "Home" => special(glut::GLUT_KEY_HOME),
        "End" => special(glut::GLUT_KEY_END),
        "Escape" | "Esc" => ascii(27),
        "Space" => ascii(b' '),
        f if f.starts_with('F') && f.len() > 1 => {
            let n: i32 = f[1..].parse().ok()?;
            (1..=12).contains(&n).then_some(Event::Special {
                key: glut::GLUT_KEY_F1 + n - 1,
                x,
                y,
            })
        }
        c if c.len() == 1 && c.is_ascii() => ascii(c.as_bytes()[0]),
        _ => None,
    }
}
