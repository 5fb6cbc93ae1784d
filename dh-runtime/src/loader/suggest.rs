//! "Did you mean" suggestions for misspelt keys and values.

/// The candidate closest to `word`, if it is a plausible misspelling of it (a small edit distance,
/// counting a swap of neighbours as one edit, relative to the word's length).
pub(crate) fn closest<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let word = word.to_lowercase();
    let allowed = match word.chars().count() {
        0 => return None,
        1 => 0,
        2 => 1,
        3..=5 => 2,
        _ => 3,
    };
    candidates
        .iter()
        .map(|&candidate| (edit_distance(&word, candidate), candidate))
        .filter(|&(distance, _)| distance <= allowed)
        .min_by_key(|&(distance, _)| distance)
        .map(|(_, candidate)| candidate)
}

/// Optimal-string-alignment distance: insertions, deletions, substitutions and adjacent swaps.
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    // Misspelt keys are short; anything long is no misspelling of ours, and this bounds the work.
    if a.len() > 64 || b.len() > 64 {
        return usize::MAX;
    }
    let width = b.len() + 1;
    let mut table = vec![0usize; (a.len() + 1) * width];
    for (i, row) in table.chunks_mut(width).enumerate() {
        row[0] = i;
    }
    for (j, cell) in table.iter_mut().take(width).enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (table[(i - 1) * width + j] + 1)
                .min(table[i * width + j - 1] + 1)
                .min(table[(i - 1) * width + j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(table[(i - 2) * width + j - 2] + 1);
            }
            table[i * width + j] = best;
        }
    }
    table[a.len() * width + b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    const JOINT_KEYS: &[&str] = &[
        "alpha", "a", "d", "theta", "name", "type", "limits", "velocity",
    ];

    #[test]
    fn near_misses_are_suggested() {
        assert_eq!(closest("alpah", JOINT_KEYS), Some("alpha"));
        assert_eq!(closest("thetta", JOINT_KEYS), Some("theta"));
        assert_eq!(closest("limit", JOINT_KEYS), Some("limits"));
        assert_eq!(closest("Velocity", JOINT_KEYS), Some("velocity"));
        assert_eq!(
            closest("modifed", &["modified", "standard"]),
            Some("modified")
        );
    }

    #[test]
    fn unrelated_words_are_not() {
        assert_eq!(closest("colour", JOINT_KEYS), None);
        assert_eq!(closest("", JOINT_KEYS), None);
        assert_eq!(closest(&"x".repeat(10_000), JOINT_KEYS), None);
    }

    #[test]
    fn distances() {
        assert_eq!(edit_distance("alpah", "alpha"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
    }
}
