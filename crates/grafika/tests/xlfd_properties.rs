//! XLFD names under random input: parsing never panics and either fails with a message or gives
//! fields that format back to a name that parses to the same fields; a parsed name matches its
//! own formatting; pattern matching ends quickly on hostile patterns. Inputs that ever found a
//! bug stay in xlfd_properties.proptest-regressions.

use grafika::text::xlfd::{matches, Xlfd};
use proptest::prelude::*;

/// Field values, valid or not.
fn field() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("*".to_string()),
        Just(String::new()),
        "[a-z]{1,8}",
        "[0-9]{1,4}",
        "[0-9]{9,12}",
        "[rRiIoOpPmMcC]{1,2}",
        "[a-z0-9*?]{1,6}",
        "[ -~]{0,6}",
    ]
}

/// Names of 12 to 16 fields, most of them 14.
fn name() -> impl Strategy<Value = String> {
    prop::collection::vec(field(), 12..=16).prop_map(|f| format!("-{}", f.join("-")))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn parsing_never_panics_and_round_trips(n in name()) {
        match Xlfd::parse(&n) {
            Ok(x) => {
                let again = Xlfd::parse(&x.to_string()).expect("a formatted name parses");
                prop_assert_eq!(&again, &x);
                prop_assert!(matches(&x.to_string(), &x.to_string()));
                // Every specified field survives: the name matches its own formatting when
                // it has no wildcards.
                if !n.contains(['*', '?']) {
                    prop_assert!(matches(&x.to_string(), &n));
                }
                let _ = x.attributes();
            }
            Err(e) => prop_assert!(e.to_string().contains("XLFD")),
        }
    }

    #[test]
    fn arbitrary_text_is_rejected_or_parsed_without_panic(s in "\\PC{0,80}") {
        let _ = Xlfd::parse(&s);
        let _ = matches(&s, "-adobe-helvetica-bold-o-normal--12-120-75-75-p-69-iso8859-1");
    }

    #[test]
    fn star_patterns_match_like_a_regular_expression(p in "[a*?-]{0,12}", n in "[ab-]{0,12}") {
        // The same pattern as a regular expression, matched by brute force.
        fn brute(p: &[u8], n: &[u8]) -> bool {
            match p.first() {
                None => n.is_empty(),
                Some(b'*') => (0..=n.len()).any(|k| brute(&p[1..], &n[k..])),
                Some(&c) => !n.is_empty() && (c == b'?' || c == n[0]) && brute(&p[1..], &n[1..]),
            }
        }
        prop_assert_eq!(matches(&p, &n), brute(p.as_bytes(), n.as_bytes()));
    }
}
