//! Writes the seed corpus to `fuzz/corpus/<target>/<name>` (run from `fuzz/`:
//! `RUSTFLAGS="--cfg fuzzing" RUSTC_BOOTSTRAP=1 cargo run --example write_seeds`), after a
//! change of the serialized state's payload or of the call format. `cfg(fuzzing)` gives the
//! states the fuzz build's step limit (`Settings::MAX_STEPS_PER_ADVANCE`): a state with
//! another one is refused there.

use std::path::Path;

fn main() -> std::io::Result<()> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    for (target, name, bytes) in raildrive_fuzz::seeds::all() {
        let dir = root.join(target);
        std::fs::create_dir_all(&dir)?;
        std::fs::write(dir.join(name), &bytes)?;
        println!("{target}/{name}: {} bytes", bytes.len());
    }
    Ok(())
}
