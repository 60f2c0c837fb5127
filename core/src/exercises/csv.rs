//! RFC 4180 CSV, as a class's answers arrive from a spreadsheet or an LMS export: fields split
//! by commas, records by CRLF or LF, a field in double quotes may hold commas, line breaks and
//! `""` for a quote. Written back the same way: a field is quoted only when it must be.

/// The records of `text`, each a list of fields; a last line break makes no empty record. The
/// error names the line of a quote left open (the only way such a file is malformed).
pub fn parse(text: &str) -> Result<Vec<Vec<String>>, String> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text); // a spreadsheet's byte-order mark
    let (mut records, mut record, mut field) = (Vec::new(), Vec::new(), String::new());
    let (mut quoted, mut line, mut opened_on) = (false, 1usize, 0usize);
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            (true, '"') => quoted = false,
            (true, c) => {
                line += usize::from(c == '\n');
                field.push(c);
            }
            (false, '"') if field.is_empty() => {
                quoted = true;
                opened_on = line;
            }
            (false, ',') => record.push(std::mem::take(&mut field)),
            (false, '\r') if chars.peek() == Some(&'\n') => {}
            (false, '\n') => {
                line += 1;
                record.push(std::mem::take(&mut field));
                records.push(std::mem::take(&mut record));
            }
            (false, c) => field.push(c),
        }
    }
    if quoted {
        return Err(format!("line {opened_on}: a quoted field is not closed"));
    }
    if !field.is_empty() || !record.is_empty() {
        record.push(field);
        records.push(record);
    }
    Ok(records)
}

/// One record, its fields quoted where they hold a comma, a quote or a line break, ended by
/// CRLF as RFC 4180 writes it.
#[must_use]
pub fn record(fields: &[String]) -> String {
    let field = |f: &String| {
        if f.contains([',', '"', '\n', '\r']) { format!("\"{}\"", f.replace('"', "\"\"")) } else { f.clone() }
    };
    let mut out = fields.iter().map(field).collect::<Vec<_>>().join(",");
    out.push_str("\r\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn quotes_commas_and_line_breaks_are_read_as_rfc_4180_says() {
        let text = "student,state,answer\r\n\"Lovelace, Ada\",\"ex=quat&seed=2\",\"q=1,0,0,0\"\r\n\"Say \"\"hi\"\"\",x,\"two\nlines\"\nlast,,";
        let rows = parse(text).unwrap();
        assert_eq!(rows[0], ["student", "state", "answer"]);
        assert_eq!(rows[1], ["Lovelace, Ada", "ex=quat&seed=2", "q=1,0,0,0"]);
        assert_eq!(rows[2], ["Say \"hi\"", "x", "two\nlines"]);
        assert_eq!(rows[3], ["last", "", ""]);
        assert_eq!(rows.len(), 4);
        assert_eq!(parse("\u{feff}a\n").unwrap(), [["a"]]);
        assert_eq!(parse("a,\"b\nc\n").unwrap_err(), "line 1: a quoted field is not closed");
        assert_eq!(record(&["Lovelace, Ada".into(), "q=1,0,0,0".into(), "plain".into()]), "\"Lovelace, Ada\",\"q=1,0,0,0\",plain\r\n");
    }

    proptest! {
        /// Any fields written out read back as they were.
        #[test]
        fn records_read_back(rows in proptest::collection::vec(proptest::collection::vec("[a-z,\" \n=&]{0,8}", 1..5), 1..5)) {
            // A record of one empty field writes an empty line, which reads as no record.
            prop_assume!(rows.iter().all(|r| r.len() > 1 || !r[0].is_empty()));
            let text: String = rows.iter().map(|r| record(r)).collect();
            prop_assert_eq!(parse(&text).unwrap(), rows);
        }
    }
}
