//! CSV on stdout through a locked, buffered writer; a closed pipe ends the output quietly.

use crate::CliError;
use std::cell::RefCell;
use std::io::{self, BufWriter, Write};
use std::rc::Rc;

thread_local! {
    /// Where [`capture`] collects the CSV written on this thread instead of stdout.
    static CAPTURED: RefCell<Option<Rc<RefCell<Vec<u8>>>>> = const { RefCell::new(None) };
}

/// A writer into a captured buffer.
struct Captured(Rc<RefCell<Vec<u8>>>);

impl Write for Captured {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.0.borrow_mut().extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

/// Runs `f` with the CSV it writes collected instead of printed, and gives that text: for a
/// program that embeds the CLI.
pub fn capture<R>(f: impl FnOnce() -> R) -> (R, String) {
    let buffer = Rc::new(RefCell::new(Vec::new()));
    let before = CAPTURED.with(|c| c.replace(Some(buffer.clone())));
    let out = f();
    CAPTURED.with(|c| c.replace(before));
    let text = String::from_utf8_lossy(&buffer.borrow()).into_owned();
    (out, text)
}

/// Shortest round-trip text of a float (`1e-10`, `0.001`, `841.0`).
pub fn fmt_f64(v: f64) -> String {
    // Print -0.0 as 0.0.
    let v = if v == 0.0 { 0.0 } else { v };
    ryu::Buffer::new().format(v).to_string()
}

/// An optimum's travel bounds in a summary: the limit of a symmetric rattle space, `none`, or
/// each side's, in Python's order (`compression:0.03,extension:0.05`; a free side is `inf`).
pub fn fmt_travel(b: &qvm_core::analysis::clairvoyant::TravelBounds) -> String {
    let side = |l: Option<f64>| l.map_or("inf".into(), fmt_f64);
    match (b.symmetric_limit(), b.any()) {
        (Some(l), _) => fmt_f64(l),
        (None, false) => "none".into(),
        (None, true) => format!(
            "compression:{},extension:{}",
            side(b.compression),
            side(b.extension)
        ),
    }
}

/// `v` for a person to read in a table: at most six significant digits, trailing zeros
/// dropped, exponent notation only for very small or large magnitudes (`6.66667`, `295`, `1e-6`).
pub fn fmt_short(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        return "0".into();
    }
    if !(1e-4..1e9).contains(&a) {
        let s = format!("{v:.5e}");
        let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        return format!("{mantissa}e{exp}");
    }
    let decimals = (5 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A CSV writer on stdout that remembers the first write error.
pub struct CsvOut {
    writer: csv::Writer<Box<dyn Write>>,
    error: Option<io::Error>,
    buffer: Vec<String>,
}

fn classify(e: io::Error) -> CliError {
    if e.kind() == io::ErrorKind::BrokenPipe {
        CliError::ClosedPipe
    } else {
        CliError::Runtime(format!("cannot write to stdout: {e}"))
    }
}

fn io_of(e: csv::Error) -> io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(e) => e,
        other => io::Error::other(format!("{other:?}")),
    }
}

impl CsvOut {
    /// A writer on the process's stdout.
    pub fn stdout() -> Self {
        let sink: Box<dyn Write> = match CAPTURED.with(|c| c.borrow().clone()) {
            Some(buffer) => Box::new(Captured(buffer)),
            None => Box::new(BufWriter::with_capacity(1 << 16, io::stdout().lock())),
        };
        CsvOut {
            writer: csv::Writer::from_writer(sink),
            error: None,
            buffer: Vec::new(),
        }
    }

    /// Write the header row.
    pub fn header(&mut self, names: &[&str]) -> Result<(), CliError> {
        self.writer
            .write_record(names)
            .map_err(|e| classify(io_of(e)))
    }

    /// Write a row of text fields.
    pub fn row(&mut self, fields: &[String]) -> Result<(), CliError> {
        self.writer
            .write_record(fields)
            .map_err(|e| classify(io_of(e)))
    }

    /// Write a row of floats; returns `false` once writing has failed (so a producer can stop).
    pub fn row_f64(&mut self, values: &[f64]) -> bool {
        if self.error.is_some() {
            return false;
        }
        self.buffer.clear();
        self.buffer.extend(values.iter().map(|v| fmt_f64(*v)));
        match self.writer.write_record(&self.buffer) {
            Ok(()) => true,
            Err(e) => {
                self.error = Some(io_of(e));
                false
            }
        }
    }

    /// Flush, reporting the first error (a closed pipe is not a failure).
    pub fn finish(mut self) -> Result<(), CliError> {
        if let Some(e) = self.error.take() {
            return Err(classify(e));
        }
        self.writer.flush().map_err(classify)?;
        match self.writer.into_inner() {
            Ok(mut w) => w.flush().map_err(classify),
            Err(e) => Err(classify(io::Error::other(e.to_string()))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::fmt_short;

    #[test]
    fn short_numbers_read_as_written() {
        for (v, want) in [
            (295.0, "295"),
            (6.666666666666667, "6.66667"),
            (0.001, "0.001"),
            (1e-6, "1e-6"),
            (1e-9, "1e-9"),
            (0.000256, "0.000256"),
            (-2512.0, "-2512"),
            (15302.0, "15302"),
            (2.5e12, "2.5e12"),
            (0.1 + 0.2, "0.3"),
        ] {
            assert_eq!(fmt_short(v), want);
        }
    }
}
