//! Input and output at the edge of the tool: measured records, scatter diagrams, tables in their
//! three formats (table, CSV, JSON) with the conventions header, and atomic file writes.

pub mod atomic;
pub mod records;
pub mod scatter;
pub mod table;

pub use atomic::{write_atomic, write_files};
pub use table::{format_num, header, Cell, Format, Table, CONVENTIONS};
