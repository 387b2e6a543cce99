//! A soak run through the C ABI (issue 23): tests/c/soak.c animates a lit scene headless for
//! 100,000 frames (display lists and textures made and deleted every 50th frame, reads every
//! 10th); after the first tenth its resident memory stays within 512 kB of where it was, and
//! its open descriptors and threads do not change.

use super::*;

#[test]
fn a_hundred_thousand_frames_keep_memory_descriptors_and_threads_flat() {
    let exe = build(Way::DropIn, "soak", &["soak.c"], OSMESA_LIBS);
    let out = run(&exe, &["100000"], &[]);
    check_ok("soak", &out);
    let text = String::from_utf8_lossy(&out.stdout);
    // `frame F rss KB fds N threads T`, ten of them.
    let samples: Vec<[i64; 4]> = text
        .lines()
        .filter(|l| l.starts_with("frame "))
        .map(|l| {
            let w: Vec<i64> = l
                .split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect();
            [w[0], w[1], w[2], w[3]]
        })
        .collect();
    assert_eq!(samples.len(), 10, "{text}");
    let [_, rss, fds, threads] = samples[0];
    for s in &samples[1..] {
        assert!(s[1] - rss <= 512, "resident memory grew: {text}");
        assert_eq!(
            (s[2], s[3]),
            (fds, threads),
            "descriptors or threads changed: {text}"
        );
    }
    assert!(
        text.lines().last().unwrap_or("").starts_with("done"),
        "{text}"
    );
}
