{% for line in banner %}//! {{ line }}
{% endfor -%}
//!
//! The build script of every crate of the generated set: the facade at the set's root, `base`,
//! and each arm's crate under `arms/`. A crate builds only from one whole set of generated
//! files. hinfgen-codegen writes the set with a journaled commit: while the root's `.commit/`
//! exists, a commit is unfinished and the crates may hold old and new files side by side. Every
//! file of the crate must also have the digest the root's `SHA256SUMS` lists for it. Otherwise
//! the build stops with one line that says what to run.
//!
//! Each crate watches only its own files, so a changed arm reruns this script (and recompiles)
//! for that arm's crate and the facade alone; any crate whose files a commit touched runs it.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

const STAMP: &str = "SHA256SUMS";
const STAGING: &str = ".commit";
const REGENERATE: &str = "{{ regenerate }}";
/// The facade's package name; `base` is `<facade>-base`, one folder below the set's root, and
/// each arm's crate `<facade>-<arm>`, two folders below.
const FACADE: &str = "{{ package }}";

fn main() {
    let dir = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let dir = Path::new(&dir);
    let package = std::env::var("CARGO_PKG_NAME").unwrap_or_else(|_| FACADE.to_owned());
    let depth = if package == format!("{FACADE}-base") {
        1
    } else if package.starts_with(&format!("{FACADE}-")) {
        2
    } else {
        0
    };
    let mut watched = vec!["Cargo.toml", "src"];
    if depth == 0 {
        watched.push(STAMP);
    }
    for path in watched {
        println!("cargo::rerun-if-changed={path}");
    }
    let root: PathBuf = (0..depth).fold(dir.to_path_buf(), |p, _| p.join(".."));
    let prefix = if depth == 0 {
        String::new()
    } else {
        let parts: Vec<String> = dir
            .components()
            .rev()
            .take(depth)
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect();
        parts.iter().rev().map(|p| format!("{p}/")).collect()
    };
    if let Err(problem) = check(&root, &prefix) {
        println!("cargo::error={}: {problem}", dir.display());
        std::process::exit(1);
    }
}

/// The first reason the files under `root` whose paths start with `prefix` (all files for an
/// empty prefix) are not one whole set, if any.
fn check(root: &Path, prefix: &str) -> Result<(), String> {
    if root.join(STAGING).exists() {
        return Err(format!(
            "a commit of the generated files was interrupted ({STAGING}/ is present), so they may mix two \
             versions; run `{REGENERATE}` to complete it"
        ));
    }
    let stamp = std::fs::read_to_string(root.join(STAMP))
        .map_err(|e| format!("cannot read {STAMP} ({e}); run `{REGENERATE}`"))?;
    for line in stamp.lines() {
        let (digest, path) = line.split_once("  ").ok_or_else(|| format!("{STAMP}: malformed line {line:?}"))?;
        if !path.starts_with(prefix) {
            continue;
        }
        let bytes = std::fs::read(root.join(path))
            .map_err(|e| format!("{path}: listed in {STAMP} but cannot be read ({e}); run `{REGENERATE}`"))?;
        if sha256_hex(&bytes) != digest {
            return Err(format!(
                "{path}: differs from the digest in {STAMP} (edited by hand, or from another set); run \
                 `{REGENERATE}`"
            ));
        }
    }
    Ok(())
}

/// SHA-256 (FIPS 180-4) of `data`, as lower-case hex.
fn sha256_hex(data: &[u8]) -> String {
    const K: [u32; 64] = [
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
        0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
        0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
        0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
        0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
        0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
        0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2,
    ];
    let mut h: [u32; 8] =
        [0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19];
    let mut message = data.to_vec();
    message.push(0x80);
    while message.len() % 64 != 56 {
        message.push(0);
    }
    message.extend_from_slice(&((data.len() as u64).wrapping_mul(8)).to_be_bytes());
    for block in message.chunks_exact(64) {
        let mut w = [0u32; 64];
        for (t, word) in block.chunks_exact(4).enumerate() {
            w[t] = u32::from_be_bytes([word[0], word[1], word[2], word[3]]);
        }
        for t in 16..64 {
            let s0 = w[t - 15].rotate_right(7) ^ w[t - 15].rotate_right(18) ^ (w[t - 15] >> 3);
            let s1 = w[t - 2].rotate_right(17) ^ w[t - 2].rotate_right(19) ^ (w[t - 2] >> 10);
            w[t] = w[t - 16].wrapping_add(s0).wrapping_add(w[t - 7]).wrapping_add(s1);
        }
        let [mut a, mut b, mut c, mut d, mut e, mut f, mut g, mut hh] = h;
        for t in 0..64 {
            let s1 = e.rotate_right(6) ^ e.rotate_right(11) ^ e.rotate_right(25);
            let ch = (e & f) ^ (!e & g);
            let t1 = hh.wrapping_add(s1).wrapping_add(ch).wrapping_add(K[t]).wrapping_add(w[t]);
            let s0 = a.rotate_right(2) ^ a.rotate_right(13) ^ a.rotate_right(22);
            let maj = (a & b) ^ (a & c) ^ (b & c);
            let t2 = s0.wrapping_add(maj);
            (hh, g, f, e, d, c, b, a) = (g, f, e, d.wrapping_add(t1), c, b, a, t1.wrapping_add(t2));
        }
        for (x, y) in h.iter_mut().zip([a, b, c, d, e, f, g, hh]) {
            *x = x.wrapping_add(y);
        }
    }
    h.iter().fold(String::with_capacity(64), |mut out, x| {
        let _ = write!(out, "{x:08x}");
        out
    })
}
