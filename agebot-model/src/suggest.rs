//! Did-you-mean suggestions for misspelt names.

/// The candidate closest to `word` when it is close enough to be a plausible typo.
///
/// Closeness is the Jaro–Winkler similarity (from `strsim`), which favours shared prefixes, the
/// common shape of typos in field names (`alpah` for `alpha`, `mas` for `mass`).
#[must_use]
pub fn did_you_mean<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (strsim::jaro_winkler(word, c), c))
        .filter(|(score, _)| *score >= 0.8)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_the_nearest_field() {
        let fields = ["name", "type", "theta", "d", "a", "alpha", "offset", "link"];
        assert_eq!(did_you_mean("alpah", fields), Some("alpha"));
        assert_eq!(did_you_mean("lnk", fields), Some("link"));
        assert_eq!(did_you_mean("velocity", fields), None);
    }
}
