//! `searisk`: early-design seakeeping risk from the command line.
//!
//! Exit codes: 0 success; 1 bad input (the message names the field, the value and the allowed
//! range); 2 usage error (unknown option, malformed argument).

fn main() -> std::process::ExitCode {
    searisk_cli::run()
}
