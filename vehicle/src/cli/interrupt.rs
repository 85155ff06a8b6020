//! Ctrl-C: the first one sets a flag that runs poll after every step (they stop, the
//! CSV is flushed and the manifest says `interrupted`, exit 130); a second one ends the
//! process at once with 130, for a program that is not in a run.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

static FLAG: AtomicBool = AtomicBool::new(false);
static INSTALLED: OnceLock<bool> = OnceLock::new();

/// The flag Ctrl-C sets, with the handler installed (once per process). `None` if no
/// handler could be installed (then Ctrl-C ends the process as usual).
pub fn ctrl_c_flag() -> Option<&'static AtomicBool> {
    let installed = *INSTALLED.get_or_init(|| {
        ctrlc::set_handler(|| {
            if FLAG.swap(true, Ordering::SeqCst) {
                std::process::exit(130);
            }
        })
        .is_ok()
    });
    installed.then_some(&FLAG)
}
