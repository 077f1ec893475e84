//! Plain data: what specs are read from, as a JS object or a JSON text gives it.
//!
//! The binding turns a JS value into [`Data`]; [`Data::from_json`] reads JSON. The spec
//! readers ([`crate::CurveSpec::from_data`], [`crate::animation::AnimationSpec::from_data`],
//! [`crate::ease::Ease::from_data`]) then take fields one by one with the helpers here, so
//! every error names the field's path (`points[2][0]`) and the rule it breaks.

use crate::spec::error::SpecError;

/// A JSON-like value.
#[derive(Clone, Debug, PartialEq)]
pub enum Data {
    /// `null`, `undefined`, or a field that is not there.
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// A number.
    Number(f64),
    /// A string.
    String(String),
    /// An array whose items are all numbers, the empty array included.
    Numbers(Vec<f64>),
    /// An array whose items are all arrays of `width ≥ 1` numbers (points, say), row
    /// after row.
    Rows {
        /// The numbers per row.
        width: usize,
        /// The rows, one after another.
        values: Vec<f64>,
    },
    /// Any other array.
    Array(Vec<Data>),
    /// An object's fields, in order.
    Object(Vec<(String, Data)>),
    /// Anything else a JS value can be (a function, a symbol, a bigint), by its `typeof`.
    Other(String),
}

/// The deepest nesting read: specs are three levels deep.
pub const MAX_DEPTH: usize = 64;

impl Data {
    /// An array: [`Data::Numbers`] when every item is a number, [`Data::Rows`] when every
    /// item is an array of the same number (≥ 1) of numbers, else [`Data::Array`].
    pub fn array(items: Vec<Data>) -> Data {
        let number = |d: &Data| match d {
            Data::Number(x) => Some(*x),
            _ => None,
        };
        if items.iter().all(|d| number(d).is_some()) {
            return Data::Numbers(items.iter().filter_map(number).collect());
        }
        let width = match items.first() {
            Some(Data::Numbers(v)) => v.len(),
            _ => 0,
        };
        let same = |d: &Data| matches!(d, Data::Numbers(v) if v.len() == width);
        if width == 0 || !items.iter().all(same) {
            return Data::Array(items);
        }
        let mut values = Vec::with_capacity(width * items.len());
        for d in &items {
            if let Data::Numbers(v) = d {
                values.extend_from_slice(v);
            }
        }
        Data::Rows { width, values }
    }

    /// What the value is, for "invalid type" errors: `number 5`, `string "a"`, `an array`.
    pub fn describe(&self) -> String {
        match self {
            Data::Null => "null".into(),
            Data::Bool(b) => format!("boolean `{b}`"),
            Data::Number(x) => format!("number {}", crate::export::number::Num(*x)),
            Data::String(s) => format!("string \"{s}\""),
            Data::Numbers(_) | Data::Rows { .. } | Data::Array(_) => "an array".into(),
            Data::Object(_) => "an object".into(),
            Data::Other(t) => t.clone(),
        }
    }

    /// Read a JSON text (RFC 8259), nested at most 64 deep (`MAX_DEPTH`).
    pub fn from_json(text: &str) -> Result<Data, SpecError> {
        let mut p = Json {
            s: text.as_bytes(),
            at: 0,
        };
        let data = p.value(0)?;
        p.space();
        if p.at < p.s.len() {
            return Err(p.error("unexpected text after the value"));
        }
        Ok(data)
    }
}

/// "invalid type: …, expected …" at `field`.
pub fn invalid(field: &str, got: &Data, expected: &str) -> SpecError {
    SpecError::new(
        field,
        format!("invalid type: {}, expected {expected}", got.describe()),
    )
}

/// A number, or `None` for null.
pub fn number(field: &str, d: Data) -> Result<Option<f64>, SpecError> {
    match d {
        Data::Null => Ok(None),
        Data::Number(x) => Ok(Some(x)),
        d => Err(invalid(field, &d, "a number")),
    }
}

/// A boolean, or `None` for null.
pub fn boolean(field: &str, d: Data) -> Result<Option<bool>, SpecError> {
    match d {
        Data::Null => Ok(None),
        Data::Bool(b) => Ok(Some(b)),
        d => Err(invalid(field, &d, "a boolean")),
    }
}

/// An array of numbers, or `None` for null.
pub fn numbers(field: &str, d: Data) -> Result<Option<Vec<f64>>, SpecError> {
    match d {
        Data::Null => Ok(None),
        Data::Numbers(v) => Ok(Some(v)),
        // Its first item is an array.
        Data::Rows { .. } => Err(invalid(
            &format!("{field}[0]"),
            &Data::Numbers(Vec::new()),
            "a number",
        )),
        Data::Array(items) => {
            let i = items
                .iter()
                .position(|d| !matches!(d, Data::Number(_)))
                .unwrap_or(0);
            let got = items.get(i).unwrap_or(&Data::Null);
            Err(invalid(&format!("{field}[{i}]"), got, "a number"))
        }
        d => Err(invalid(field, &d, "an array of numbers")),
    }
}

/// An array of arrays of numbers, all of one length (points, tangents): that length and the
/// numbers row after row, or `None` for null. The empty array is `(0, [])`.
pub fn vectors(field: &str, d: Data) -> Result<Option<(usize, Vec<f64>)>, SpecError> {
    let items = match d {
        Data::Null => return Ok(None),
        Data::Rows { width, values } => return Ok(Some((width, values))),
        Data::Numbers(v) if v.is_empty() => return Ok(Some((0, Vec::new()))),
        Data::Numbers(v) => {
            return Err(invalid(
                &format!("{field}[0]"),
                &Data::Number(v[0]),
                "an array",
            ))
        }
        Data::Array(items) => items,
        d => return Err(invalid(field, &d, "an array of points")),
    };
    // Irregular: find the first item that is not like the first (or not numbers at all).
    let mut width = None;
    let mut values = Vec::new();
    for (i, item) in items.into_iter().enumerate() {
        let at = || format!("{field}[{i}]");
        let v = match item {
            Data::Numbers(v) => v,
            d => {
                let e = numbers(&at(), d).err();
                return Err(e.unwrap_or_else(|| invalid(&at(), &Data::Null, "an array")));
            }
        };
        let w = *width.get_or_insert(v.len());
        if v.len() != w {
            let rule = format!("must have {w} coordinates like {field}[0], got {}", v.len());
            return Err(SpecError::new(at(), rule));
        }
        values.extend_from_slice(&v);
    }
    Ok(Some((width.unwrap_or(0), values)))
}

/// One of the named `choices`, or `None` for null.
pub fn choice<T: Copy>(
    field: &str,
    d: Data,
    choices: &[(&str, T)],
) -> Result<Option<T>, SpecError> {
    let name = match d {
        Data::Null => return Ok(None),
        Data::String(s) => s,
        d => return Err(invalid(field, &d, "a string")),
    };
    match choices.iter().find(|(n, _)| *n == name) {
        Some((_, v)) => Ok(Some(*v)),
        None => {
            let names = list(choices.iter().map(|(n, _)| *n), "`");
            let rule = format!("unknown variant `{name}`, expected one of {names}");
            Err(SpecError::new(field, rule))
        }
    }
}

/// `items` joined by `", "`, each between `quote`s: ``"`a`, `b`"``.
pub(crate) fn list<'a>(items: impl IntoIterator<Item = &'a str>, quote: &str) -> String {
    let mut out = String::new();
    for (i, item) in items.into_iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        out.push_str(quote);
        out.push_str(item);
        out.push_str(quote);
    }
    out
}

/// An object's fields, taken one at a time. Errors about the object itself (a wrong type,
/// an unknown or a missing field) have an empty `field`: the caller names the object.
pub struct Fields(Vec<(String, Data)>);

impl Fields {
    /// The fields of `d`, which must be an object whose keys are all in `names`.
    pub fn new(d: Data, names: &[&str], what: &str) -> Result<Fields, SpecError> {
        let fields = match d {
            Data::Object(f) => f,
            d => return Err(invalid("", &d, what)),
        };
        if let Some((key, _)) = fields.iter().find(|(k, _)| !names.contains(&k.as_str())) {
            let names = list(names.iter().copied(), "`");
            let rule = format!("unknown field `{key}`, expected one of {names}");
            return Err(SpecError::new("", rule));
        }
        Ok(Fields(fields))
    }

    /// The field `name`, [`Data::Null`] when it is not there.
    pub fn take(&mut self, name: &str) -> Data {
        match self.0.iter().position(|(k, _)| k == name) {
            Some(i) => self.0.swap_remove(i).1,
            None => Data::Null,
        }
    }

    /// The field `name`, which must be there and not null.
    pub fn require(&mut self, name: &str) -> Result<Data, SpecError> {
        match self.take(name) {
            Data::Null => Err(SpecError::new("", format!("missing field `{name}`"))),
            d => Ok(d),
        }
    }
}

/// A recursive-descent JSON reader over bytes.
struct Json<'a> {
    s: &'a [u8],
    at: usize,
}

impl Json<'_> {
    fn error(&self, what: &str) -> SpecError {
        SpecError::new("json", format!("{what} at byte {}", self.at))
    }

    fn space(&mut self) {
        while matches!(self.s.get(self.at), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.at += 1;
        }
    }

    fn eat(&mut self, b: u8) -> bool {
        self.space();
        let hit = self.s.get(self.at) == Some(&b);
        self.at += usize::from(hit);
        hit
    }

    fn literal(&mut self, word: &str, d: Data) -> Result<Data, SpecError> {
        if self.s[self.at..].starts_with(word.as_bytes()) {
            self.at += word.len();
            Ok(d)
        } else {
            Err(self.error("expected a value"))
        }
    }

    fn value(&mut self, depth: usize) -> Result<Data, SpecError> {
        if depth > MAX_DEPTH {
            return Err(self.error("nested too deeply"));
        }
        self.space();
        match self.s.get(self.at) {
            Some(b'{') => {
                self.at += 1;
                let mut fields = Vec::new();
                if !self.eat(b'}') {
                    loop {
                        self.space();
                        let key = self.string()?;
                        if !self.eat(b':') {
                            return Err(self.error("expected `:`"));
                        }
                        fields.push((key, self.value(depth + 1)?));
                        if self.eat(b'}') {
                            break;
                        }
                        if !self.eat(b',') {
                            return Err(self.error("expected `,` or `}`"));
                        }
                    }
                }
                Ok(Data::Object(fields))
            }
            Some(b'[') => {
                self.at += 1;
                let mut items = Vec::new();
                if !self.eat(b']') {
                    loop {
                        items.push(self.value(depth + 1)?);
                        if self.eat(b']') {
                            break;
                        }
                        if !self.eat(b',') {
                            return Err(self.error("expected `,` or `]`"));
                        }
                    }
                }
                Ok(Data::array(items))
            }
            Some(b'"') => Ok(Data::String(self.string()?)),
            Some(b't') => self.literal("true", Data::Bool(true)),
            Some(b'f') => self.literal("false", Data::Bool(false)),
            Some(b'n') => self.literal("null", Data::Null),
            Some(b'-' | b'0'..=b'9') => self.number(),
            _ => Err(self.error("expected a value")),
        }
    }

    fn number(&mut self) -> Result<Data, SpecError> {
        let start = self.at;
        let digits = |p: &mut Self| {
            let from = p.at;
            while p.s.get(p.at).is_some_and(u8::is_ascii_digit) {
                p.at += 1;
            }
            p.at > from
        };
        self.at += usize::from(self.s[self.at] == b'-');
        let mut ok = digits(self);
        if self.s.get(self.at) == Some(&b'.') {
            self.at += 1;
            ok &= digits(self);
        }
        if matches!(self.s.get(self.at), Some(b'e' | b'E')) {
            self.at += 1;
            if matches!(self.s.get(self.at), Some(b'+' | b'-')) {
                self.at += 1;
            }
            ok &= digits(self);
        }
        let text = std::str::from_utf8(&self.s[start..self.at]).unwrap_or("");
        match text.parse::<f64>() {
            Ok(x) if ok => Ok(Data::Number(x)),
            _ => Err(self.error("malformed number")),
        }
    }

    fn string(&mut self) -> Result<String, SpecError> {
        if self.s.get(self.at) != Some(&b'"') {
            return Err(self.error("expected a string"));
        }
        self.at += 1;
        let mut out = Vec::new();
        loop {
            let Some(&b) = self.s.get(self.at) else {
                return Err(self.error("unterminated string"));
            };
            self.at += 1;
            match b {
                b'"' => break,
                b'\\' => {
                    let Some(&e) = self.s.get(self.at) else {
                        return Err(self.error("unterminated string"));
                    };
                    self.at += 1;
                    let c = match e {
                        b'"' | b'\\' | b'/' => e as char,
                        b'b' => '\u{8}',
                        b'f' => '\u{c}',
                        b'n' => '\n',
                        b'r' => '\r',
                        b't' => '\t',
                        b'u' => self.unicode()?,
                        _ => return Err(self.error("unknown escape")),
                    };
                    out.extend_from_slice(c.encode_utf8(&mut [0; 4]).as_bytes());
                }
                _ => out.push(b),
            }
        }
        String::from_utf8(out).map_err(|_| self.error("invalid UTF-8"))
    }

    /// The character of a `\uXXXX` escape, `self.at` just past the `\u`. Characters beyond
    /// U+FFFF are written as a UTF-16 surrogate pair, two escapes: a high surrogate
    /// `\uD800–\uDBFF` then a low one `\uDC00–\uDFFF`, for `0x10000 + (hi − 0xD800)·2¹⁰ +
    /// (lo − 0xDC00)` (RFC 8259 §7). A surrogate that is not part of such a pair is an error
    /// at the byte of its escape.
    fn unicode(&mut self) -> Result<char, SpecError> {
        let start = self.at - 2;
        let hex = |p: &mut Self| -> Result<u32, SpecError> {
            let h =
                p.s.get(p.at..p.at + 4)
                    .and_then(|h| std::str::from_utf8(h).ok())
                    .filter(|h| h.bytes().all(|b| b.is_ascii_hexdigit()))
                    .and_then(|h| u32::from_str_radix(h, 16).ok())
                    .ok_or_else(|| p.error("malformed \\u escape"))?;
            p.at += 4;
            Ok(h)
        };
        let lone = |code: u32| {
            let rule = format!(
                "lone surrogate \\u{code:04X} (a high surrogate \\uD800–\\uDBFF must be \
                 followed by a low one, \\uDC00–\\uDFFF) at byte {start}"
            );
            SpecError::new("json", rule)
        };
        let hi = hex(self)?;
        let code = match hi {
            0xD800..=0xDBFF => {
                if !self.s[self.at..].starts_with(b"\\u") {
                    return Err(lone(hi));
                }
                self.at += 2;
                let lo = hex(self)?;
                if !(0xDC00..=0xDFFF).contains(&lo) {
                    return Err(lone(hi));
                }
                0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
            }
            0xDC00..=0xDFFF => return Err(lone(hi)),
            _ => hi,
        };
        char::from_u32(code).ok_or_else(|| self.error("malformed \\u escape"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn json(s: &str) -> Data {
        Data::from_json(s).unwrap()
    }

    #[test]
    fn reads_json() {
        assert_eq!(json("null"), Data::Null);
        assert_eq!(json(" true "), Data::Bool(true));
        assert_eq!(json("-1.5e2"), Data::Number(-150.0));
        assert_eq!(json("[]"), Data::Numbers(vec![]));
        assert_eq!(json("[1, 2]"), Data::Numbers(vec![1.0, 2.0]));
        assert_eq!(
            json(r#"[1, "a"]"#),
            Data::Array(vec![Data::Number(1.0), Data::String("a".into())])
        );
        assert_eq!(
            json(r#"{"k": "a\"\\\n\u00e9\ud83d\ude00", "n": {}}"#),
            Data::Object(vec![
                ("k".into(), Data::String("a\"\\\né😀".into())),
                ("n".into(), Data::Object(vec![])),
            ])
        );
        for bad in [
            "",
            "[1,]",
            "{\"a\" 1}",
            "01x",
            "-",
            "1.",
            "\"abc",
            "tru",
            "[1] 2",
            "\"\\q\"",
        ] {
            let e = Data::from_json(bad).unwrap_err();
            assert_eq!(e.field, "json", "{bad}");
        }
        let deep = "[".repeat(MAX_DEPTH + 2) + &"]".repeat(MAX_DEPTH + 2);
        assert!(Data::from_json(&deep)
            .unwrap_err()
            .rule
            .contains("nested too deeply"));
    }

    #[test]
    fn readers_name_the_field_and_the_rule() {
        assert_eq!(number("a", Data::Null), Ok(None));
        assert_eq!(
            number("a", json("\"x\"")).unwrap_err().to_string(),
            "a: invalid type: string \"x\", expected a number"
        );
        assert_eq!(numbers("v", json("[1, true]")).unwrap_err().field, "v[1]");
        assert_eq!(
            vectors("p", json("[[1, 2], [3, \"a\"]]"))
                .unwrap_err()
                .field,
            "p[1][1]"
        );
        assert_eq!(vectors("p", json("[5]")).unwrap_err().field, "p[0]");
        assert_eq!(vectors("p", json("[]")), Ok(Some((0, vec![]))));
        assert_eq!(
            json("[[1, 2], [3, 4]]"),
            Data::Rows {
                width: 2,
                values: vec![1.0, 2.0, 3.0, 4.0]
            }
        );
        assert_eq!(
            vectors("p", json("[[1, 2], [3, 4]]")),
            Ok(Some((2, vec![1.0, 2.0, 3.0, 4.0])))
        );
        let e = vectors("p", json("[[1, 2], [3, 4, 5]]")).unwrap_err();
        assert_eq!(
            e.to_string(),
            "p[1]: must have 2 coordinates like p[0], got 3"
        );
        assert_eq!(
            vectors("p", json("[[1, 2], null]")).unwrap_err().field,
            "p[1]"
        );
        assert!(
            matches!(json("[[], []]"), Data::Array(_)),
            "no rows of width 0"
        );
        let e = choice("k", json("\"c\""), &[("a", 1), ("b", 2)]).unwrap_err();
        assert_eq!(e.rule, "unknown variant `c`, expected one of `a`, `b`");
        assert_eq!(boolean("b", json("false")), Ok(Some(false)));
    }

    #[test]
    fn fields_check_their_names() {
        let e = Fields::new(json(r#"{"a": 1, "z": 2}"#), &["a", "b"], "an object")
            .err()
            .unwrap();
        assert_eq!(e.field, "");
        assert_eq!(e.rule, "unknown field `z`, expected one of `a`, `b`");
        let e = Fields::new(json("[1]"), &["a"], "an object").err().unwrap();
        assert_eq!(e.rule, "invalid type: an array, expected an object");
        let mut f = Fields::new(json(r#"{"a": 1}"#), &["a", "b"], "").unwrap();
        assert_eq!(f.take("b"), Data::Null);
        assert_eq!(f.require("a"), Ok(Data::Number(1.0)));
        assert_eq!(f.require("a").unwrap_err().rule, "missing field `a`");
    }

    #[test]
    fn surrogates_come_in_pairs() {
        // A pair is one character; 😀 is U+1F600 = \uD83D\uDE00, 𐀀 U+10000 the first.
        assert_eq!(json(r#""\uD83D\uDE00""#), Data::String("😀".into()));
        assert_eq!(
            json(r#""\ud800\udc00x""#),
            Data::String("\u{10000}x".into())
        );
        assert_eq!(json(r#""\uDBFF\uDFFF""#), Data::String("\u{10FFFF}".into()));
        // Anything else is an error at the byte of the lone surrogate's escape.
        for (text, at) in [
            (r#""\uD800""#, 1),        // a high surrogate at the end
            (r#""\uD800\u0041""#, 1),  // followed by an escape that is not a low one
            (r#""\uD800\uD800""#, 1),  // followed by another high one
            (r#""\uD800\n""#, 1),      // followed by another escape
            (r#""\uD800A""#, 1),       // followed by a plain character
            (r#"["a", "\uDC00"]"#, 7), // a low surrogate alone
            (r#""x\uDFFF\uD800""#, 2), // low then high: the low one is alone
        ] {
            let e = Data::from_json(text).unwrap_err();
            assert_eq!(e.field, "json", "{text}");
            assert!(
                e.rule.starts_with("lone surrogate") && e.rule.ends_with(&format!(" at byte {at}")),
                "{text}: {e}"
            );
        }
        assert_eq!(
            Data::from_json(r#""\uD800""#).unwrap_err().rule,
            "lone surrogate \\uD800 (a high surrogate \\uD800–\\uDBFF must be followed by a \
             low one, \\uDC00–\\uDFFF) at byte 1"
        );
        // A pair whose second escape is malformed: that escape's error, at its digits.
        let e = Data::from_json(r#""\uD800\u00""#).unwrap_err();
        assert_eq!(e.rule, "malformed \\u escape at byte 9");
        let e = Data::from_json(r#""\u+0041""#).unwrap_err();
        assert_eq!(e.rule, "malformed \\u escape at byte 3");
    }
}
