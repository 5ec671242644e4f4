//! `searisk`: early-design seakeeping risk from the command line (see `searisk_cli::cli` for the
//! exit codes).

fn main() -> std::process::ExitCode {
    searisk_cli::run()
}
