//! "Did you mean" suggestions for misspelt words: the loader's keys and values, and the derive's
//! attribute keys and file names (`dh-macro` calls [`closest`] too, so that one rule decides what
//! counts as a typo everywhere).

/// The candidate closest to `word`, if it is a plausible misspelling of it: none but case for a
/// word of 1 character, at most 1 edit for 2 characters, 2 for 3–5, 3 for longer ones (an edit inserts, deletes or replaces a
/// character or swaps two neighbours; case is ignored). Of equally close candidates the first wins.
///
/// ```
/// use dh_runtime::loader::suggest::closest;
/// assert_eq!(closest("alpah", &["alpha", "a", "theta"]), Some(&"alpha"));
/// assert_eq!(closest("colour", &["alpha", "a", "theta"]), None);
/// ```
pub fn closest<'a, S: AsRef<str>>(word: &str, candidates: &'a [S]) -> Option<&'a S> {
    let allowed = match word.chars().count() {
        0 => return None,
        // only a difference of case
        1 => 0,
        2 => 1,
        3..=5 => 2,
        // Misspelt keys and names are short: anything long is no misspelling of ours.
        6..=64 => 3,
        _ => return None,
    };
    let word = word.to_lowercase();
    candidates
        .iter()
        .map(|candidate| {
            let distance = strsim::osa_distance(&word, &candidate.as_ref().to_lowercase());
            (distance, candidate)
        })
        .filter(|&(distance, _)| distance <= allowed)
        .min_by_key(|&(distance, _)| distance)
        .map(|(_, candidate)| candidate)
}

#[cfg(test)]
mod tests {
    use super::*;

    const JOINT_KEYS: &[&str] = &[
        "alpha", "a", "d", "theta", "name", "type", "limits", "velocity",
    ];

    fn suggestion(word: &str, candidates: &[&'static str]) -> Option<&'static str> {
        closest(word, candidates).copied()
    }

    #[test]
    fn near_misses_are_suggested() {
        assert_eq!(suggestion("alpah", JOINT_KEYS), Some("alpha"));
        assert_eq!(suggestion("thetta", JOINT_KEYS), Some("theta"));
        assert_eq!(suggestion("limit", JOINT_KEYS), Some("limits"));
        assert_eq!(suggestion("Velocity", JOINT_KEYS), Some("velocity"));
        assert_eq!(
            suggestion("modifed", &["modified", "standard"]),
            Some("modified")
        );
        assert_eq!(suggestion("fiel", &["file"]), Some("file"));
        assert_eq!(
            suggestion("unknown_kye.yaml", &["unknown_key.yaml", "unknown_key.rs"]),
            Some("unknown_key.yaml")
        );
        assert_eq!(
            suggestion("KR210.yaml", &["kr210.yaml"]),
            Some("kr210.yaml")
        );
    }

    #[test]
    fn unrelated_words_are_not() {
        assert_eq!(suggestion("colour", JOINT_KEYS), None);
        assert_eq!(suggestion("", JOINT_KEYS), None);
        assert_eq!(suggestion("x", JOINT_KEYS), None);
        assert_eq!(suggestion("A", JOINT_KEYS), Some("a"));
        assert_eq!(suggestion("robot", &["file"]), None);
        assert_eq!(suggestion("convention", &["file"]), None);
        assert_eq!(suggestion(&"x".repeat(10_000), JOINT_KEYS), None);
    }

    #[test]
    fn the_first_of_equally_close_candidates_wins() {
        assert_eq!(suggestion("ab", &["a", "b"]), Some("a"));
    }
}
