//! The decoder of the spec encoder's tape (`boundary.js`, `encode`): numbers and tags in one
//! `Float64Array`, strings joined in one text. It cannot fail: a short tape reads as nulls,
//! and a count is never taken beyond what is left of the tape.

use crate::spec::data::Data;

pub struct Tape<'a> {
    nums: &'a [f64],
    text: &'a str,
    at: usize,
    /// Where the next string starts in `text`, in bytes.
    text_at: usize,
}

impl<'a> Tape<'a> {
    pub fn new(nums: &'a [f64], text: &'a str) -> Self {
        Tape {
            nums,
            text,
            at: 0,
            text_at: 0,
        }
    }

    fn next(&mut self) -> f64 {
        let x = self.nums.get(self.at).copied().unwrap_or(f64::NAN);
        self.at += 1;
        x
    }

    /// A count, at most what is left of the tape.
    fn len(&mut self) -> usize {
        (self.next() as usize).min(self.left())
    }

    fn left(&self) -> usize {
        self.nums.len().saturating_sub(self.at)
    }

    /// The next `n` numbers (fewer if the tape ends first).
    fn numbers(&mut self, n: usize) -> Vec<f64> {
        let v = self.nums.get(self.at..).unwrap_or(&[]);
        let v = v.get(..n).unwrap_or(v).to_vec();
        self.at += n;
        v
    }

    /// The next string: as many chars of `text` as make its length in UTF-16 units (a JS
    /// string's lone surrogate arrives as U+FFFD, one unit, so the count holds).
    fn string(&mut self) -> String {
        let units = self.next() as usize;
        // `get`, not indexing: a str slicing panic would bring std's string escaping along.
        let rest = self.text.get(self.text_at..).unwrap_or("");
        let (mut count, mut end) = (0, rest.len());
        for (i, c) in rest.char_indices() {
            if count >= units {
                end = i;
                break;
            }
            count += c.len_utf16();
        }
        self.text_at += end;
        rest.get(..end).unwrap_or("").to_string()
    }

    pub fn read(&mut self) -> Data {
        match self.next() as u8 {
            1 => Data::Bool(false),
            2 => Data::Bool(true),
            3 => Data::Number(self.next()),
            4 => Data::String(self.string()),
            5 => {
                let n = self.len();
                Data::Numbers(self.numbers(n))
            }
            6 => {
                let n = self.len();
                Data::Array((0..n).map(|_| self.read()).collect())
            }
            7 => {
                let n = self.len();
                Data::Object((0..n).map(|_| (self.string(), self.read())).collect())
            }
            8 => Data::Other(self.string()),
            10 => Data::Other("a value nested too deeply".into()),
            11 => Data::Other("a value too large to read".into()),
            9 => {
                let rows = self.next() as usize;
                let width = (self.next() as usize).max(1);
                let n = rows.saturating_mul(width).min(self.left());
                Data::Rows {
                    width,
                    values: self.numbers(n - n % width),
                }
            }
            _ => Data::Null,
        }
    }
}
