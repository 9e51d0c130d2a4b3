//! Hints for misspelt names, shared by the model language and the scenario files: the known
//! names within two edits ("did you mean"), and the non-ASCII letters that look like ASCII ones
//! (a Cyrillic `а` typed for a Latin `a` reads the same and matches nothing).

/// Letters from other scripts that render like an ASCII letter or digit: the character, its
/// Unicode name and the ASCII character it is mistaken for.
const LOOKALIKES: &[(char, &str, char)] = &[
    ('\u{0430}', "CYRILLIC SMALL LETTER A", 'a'),
    ('\u{0432}', "CYRILLIC SMALL LETTER VE", 'b'),
    ('\u{0435}', "CYRILLIC SMALL LETTER IE", 'e'),
    ('\u{043A}', "CYRILLIC SMALL LETTER KA", 'k'),
    ('\u{043C}', "CYRILLIC SMALL LETTER EM", 'm'),
    ('\u{043D}', "CYRILLIC SMALL LETTER EN", 'h'),
    ('\u{043E}', "CYRILLIC SMALL LETTER O", 'o'),
    ('\u{0440}', "CYRILLIC SMALL LETTER ER", 'p'),
    ('\u{0441}', "CYRILLIC SMALL LETTER ES", 'c'),
    ('\u{0442}', "CYRILLIC SMALL LETTER TE", 't'),
    ('\u{0443}', "CYRILLIC SMALL LETTER U", 'y'),
    ('\u{0445}', "CYRILLIC SMALL LETTER HA", 'x'),
    ('\u{0455}', "CYRILLIC SMALL LETTER DZE", 's'),
    (
        '\u{0456}',
        "CYRILLIC SMALL LETTER BYELORUSSIAN-UKRAINIAN I",
        'i',
    ),
    ('\u{0458}', "CYRILLIC SMALL LETTER JE", 'j'),
    ('\u{0410}', "CYRILLIC CAPITAL LETTER A", 'A'),
    ('\u{0412}', "CYRILLIC CAPITAL LETTER VE", 'B'),
    ('\u{0415}', "CYRILLIC CAPITAL LETTER IE", 'E'),
    ('\u{041A}', "CYRILLIC CAPITAL LETTER KA", 'K'),
    ('\u{041C}', "CYRILLIC CAPITAL LETTER EM", 'M'),
    ('\u{041D}', "CYRILLIC CAPITAL LETTER EN", 'H'),
    ('\u{041E}', "CYRILLIC CAPITAL LETTER O", 'O'),
    ('\u{0420}', "CYRILLIC CAPITAL LETTER ER", 'P'),
    ('\u{0421}', "CYRILLIC CAPITAL LETTER ES", 'C'),
    ('\u{0422}', "CYRILLIC CAPITAL LETTER TE", 'T'),
    ('\u{0425}', "CYRILLIC CAPITAL LETTER HA", 'X'),
    ('\u{03B1}', "GREEK SMALL LETTER ALPHA", 'a'),
    ('\u{03B9}', "GREEK SMALL LETTER IOTA", 'i'),
    ('\u{03BA}', "GREEK SMALL LETTER KAPPA", 'k'),
    ('\u{03BD}', "GREEK SMALL LETTER NU", 'v'),
    ('\u{03BF}', "GREEK SMALL LETTER OMICRON", 'o'),
    ('\u{03C1}', "GREEK SMALL LETTER RHO", 'p'),
    ('\u{03C5}', "GREEK SMALL LETTER UPSILON", 'u'),
    ('\u{0391}', "GREEK CAPITAL LETTER ALPHA", 'A'),
    ('\u{0392}', "GREEK CAPITAL LETTER BETA", 'B'),
    ('\u{0395}', "GREEK CAPITAL LETTER EPSILON", 'E'),
    ('\u{0397}', "GREEK CAPITAL LETTER ETA", 'H'),
    ('\u{0399}', "GREEK CAPITAL LETTER IOTA", 'I'),
    ('\u{039A}', "GREEK CAPITAL LETTER KAPPA", 'K'),
    ('\u{039C}', "GREEK CAPITAL LETTER MU", 'M'),
    ('\u{039D}', "GREEK CAPITAL LETTER NU", 'N'),
    ('\u{039F}', "GREEK CAPITAL LETTER OMICRON", 'O'),
    ('\u{03A1}', "GREEK CAPITAL LETTER RHO", 'P'),
    ('\u{03A4}', "GREEK CAPITAL LETTER TAU", 'T'),
    ('\u{03A7}', "GREEK CAPITAL LETTER CHI", 'X'),
    ('\u{0131}', "LATIN SMALL LETTER DOTLESS I", 'i'),
    ('\u{FF41}', "FULLWIDTH LATIN SMALL LETTER A", 'a'),
];

/// The non-ASCII characters of `name`, each named: "`а` (U+0430 CYRILLIC SMALL LETTER A)
/// looks like `a`" for a known look-alike, "`é` (U+00E9) is not ASCII" otherwise; `None` for an
/// ASCII name.
pub fn lookalikes(name: &str) -> Option<String> {
    let mut seen: Vec<char> = Vec::new();
    let notes: Vec<String> = name
        .chars()
        .filter(|c| !c.is_ascii())
        .filter(|c| {
            let new = !seen.contains(c);
            seen.push(*c);
            new
        })
        .map(|c| match LOOKALIKES.iter().find(|(l, _, _)| *l == c) {
            Some((_, unicode, ascii)) => {
                format!("`{c}` (U+{:04X} {unicode}) looks like `{ascii}`", c as u32)
            }
            None => format!("`{c}` (U+{:04X}) is not ASCII", c as u32),
        })
        .collect();
    (!notes.is_empty()).then(|| notes.join(", "))
}

/// `name` with every known look-alike replaced by the ASCII character it looks like.
fn as_ascii(name: &str) -> String {
    name.chars()
        .map(|c| {
            LOOKALIKES
                .iter()
                .find(|(l, _, _)| *l == c)
                .map_or(c, |(_, _, ascii)| *ascii)
        })
        .collect()
}

/// The known names closest to `name` within two edits (one for a one-letter name), or the
/// known name `name` spells with look-alike letters.
pub fn similar<'a>(name: &str, known: &[&'a str]) -> Vec<&'a str> {
    let ascii = as_ascii(name);
    if ascii != name {
        let same: Vec<&str> = known.iter().copied().filter(|k| *k == ascii).collect();
        if !same.is_empty() {
            return same;
        }
    }
    let most = 2.min(name.chars().count().max(1));
    let distances: Vec<usize> = known.iter().map(|k| edit_distance(k, name)).collect();
    let Some(&best) = distances.iter().filter(|d| **d <= most).min() else {
        return Vec::new();
    };
    known
        .iter()
        .zip(&distances)
        .filter(|(_, d)| **d == best)
        .map(|(k, _)| *k)
        .collect()
}

/// The hint for an unknown `name`: its look-alike letters named, then "did you mean `a` or
/// `b`?" for the close known names; empty when there is nothing to say.
pub fn hint(name: &str, known: &[&str]) -> String {
    let mut parts = Vec::new();
    if let Some(notes) = lookalikes(name) {
        parts.push(notes);
    }
    let close = similar(name, known);
    if !close.is_empty() {
        let close: Vec<String> = close.iter().map(|n| format!("`{n}`")).collect();
        parts.push(format!("did you mean {}?", close.join(" or ")));
    }
    parts.join("; ")
}

/// Levenshtein distance in characters.
pub(crate) fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut previous = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous + usize::from(ca != *cb);
            previous = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(previous + 1);
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cyrillic_letter_is_named_and_the_latin_name_suggested() {
        let name = "thet\u{0430}_dot";
        assert_eq!(
            hint(name, &["theta", "theta_dot", "m"]),
            "`\u{0430}` (U+0430 CYRILLIC SMALL LETTER A) looks like `a`; did you mean `theta_dot`?"
        );
    }

    #[test]
    fn an_unknown_non_ascii_letter_is_named_by_its_code_point() {
        assert_eq!(
            lookalikes("caf\u{e9}").as_deref(),
            Some("`\u{e9}` (U+00E9) is not ASCII")
        );
        assert_eq!(lookalikes("theta"), None);
    }

    #[test]
    fn close_names_within_two_edits_are_suggested() {
        assert_eq!(similar("thta", &["theta", "q1", "tau"]), vec!["theta"]);
        assert_eq!(similar("zzzzz", &["theta", "q1"]), Vec::<&str>::new());
        assert_eq!(hint("zzzzz", &["theta"]), "");
    }
}
