//! `--shard K/N` and `grasp-bandit merge`: the parts of a split run, merged, write exactly what the whole
//! run writes (stdout, `--out`, `--out-dir`, `produced_by` included), and a merge refuses parts that do
//! not make one whole run.

use std::path::{Path, PathBuf};

use super::cli_support::{assert_bad_input, assert_usage_error, grasp_bandit};

/// A fresh folder for one test's files.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("grasp-bandit-shard-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Runs `args` whole, then in `n` parts and merged (parts given in reverse order); returns (the whole run's
/// stdout, the merge's stdout). `read` collects the files the run writes, read after each.
fn whole_and_merged(
    args: &[&str],
    n: usize,
    dir: &Path,
    read: impl Fn() -> Vec<String>,
) -> [(Vec<u8>, Vec<String>); 2] {
    let whole = grasp_bandit(args);
    assert!(whole.status.success(), "{}", String::from_utf8_lossy(&whole.stderr));
    let whole_files = read();
    let parts: Vec<PathBuf> = (1..=n).map(|k| dir.join(format!("part-{k}.json"))).collect();
    for (k, part) in parts.iter().enumerate() {
        let shard = format!("{}/{n}", k + 1);
        let run = grasp_bandit(&[args, &["--shard", &shard, "--part", path(part)]].concat());
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        assert!(run.stdout.is_empty(), "a part prints nothing");
    }
    let mut merge = vec!["merge"];
    merge.extend(parts.iter().rev().map(|p| path(p)));
    let merged = grasp_bandit(&merge);
    assert!(merged.status.success(), "{}", String::from_utf8_lossy(&merged.stderr));
    [(whole.stdout, whole_files), (merged.stdout, read())]
}

#[test]
fn merged_table1_parts_are_the_whole_run() {
    let dir = scratch("table1");
    let out = dir.join("table1.json");
    let args = ["table1", "--seeds", "1-2", "--objects", "whiteout,triangle-block", "--json", "--out", path(&out)];
    // 4 object runs in 3 parts: sizes 1, 1, 2.
    let [whole, merged] = whole_and_merged(&args, 3, &dir, || vec![std::fs::read_to_string(&out).unwrap()]);
    assert!(!whole.0.is_empty());
    assert_eq!(String::from_utf8_lossy(&merged.0), String::from_utf8_lossy(&whole.0), "stdout");
    assert_eq!(merged.1, whole.1, "--out");
}

#[test]
fn merged_oracle_parts_are_the_whole_run() {
    let dir = scratch("oracle");
    let maps = dir.join("maps");
    let args = [
        "oracle",
        "--objects",
        "triangle-block,bottle-top",
        "--trials-per-arm",
        "1",
        "--seed",
        "3",
        "--out-dir",
        path(&maps),
    ];
    let read = || {
        ["triangle-block", "bottle-top"]
            .map(|id| std::fs::read_to_string(maps.join(format!("{id}.json"))).unwrap())
            .to_vec()
    };
    // 1800 arms in 4 parts of 450: two parts in each object. (Two objects most of whose arms fail early,
    // so the run is short.)
    let [whole, merged] = whole_and_merged(&args, 4, &dir, read);
    assert_eq!(merged.1, whole.1, "the maps");
    let produced_by = &serde_json::from_str::<serde_json::Value>(&merged.1[0]).unwrap()["produced_by"];
    assert_eq!(produced_by["arguments"], serde_json::json!(args), "the whole run's command line");
}

#[test]
fn a_merge_refuses_parts_that_are_not_one_whole_run() {
    let dir = scratch("refuse");
    let part = |k: usize, n: usize, seed: &str| {
        let p = dir.join(format!("p{k}-{n}-{seed}.json"));
        let args = ["table1", "--seed", seed, "--objects", "ruler,mug"];
        let run = grasp_bandit(&[&args[..], &["--shard", &format!("{k}/{n}"), "--part", path(&p)]].concat());
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        p
    };
    let (a, b, other) = (part(1, 2, "1"), part(2, 2, "1"), part(2, 2, "2"));
    assert_bad_input(&grasp_bandit(&["merge", path(&a)]), "missing parts: 2/2");
    assert_bad_input(&grasp_bandit(&["merge", path(&a), path(&a), path(&b)]), "part 1/2 is given twice");
    assert_bad_input(&grasp_bandit(&["merge", path(&a), path(&other)]), "is part of another run");
    assert_usage_error(&grasp_bandit(&["table1", "--shard", "3/2", "--part", path(&a)]), &["the part must be 1 to 2"]);
    assert_usage_error(&grasp_bandit(&["table1", "--shard", "1/2"]), &["--part <FILE>"]);
}
