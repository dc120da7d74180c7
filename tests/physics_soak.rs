#![cfg(not(target_arch = "wasm32"))]
//! Soak: 1020 random picks across all 30 catalog objects (34 each, random inner arms and seeds, on two
//! threads). Every trial must stay physical: finite poses, nothing through the table, fingers on their
//! joint axes, bounded simulated time.

use grasp_bandit::grasp::GraspCell;
use grasp_bandit::objects::catalog;
use grasp_bandit::session::perceived_model;
use grasp_bandit::trial::{derive_seed, pick, TrialSettings};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

const PER_OBJECT: usize = 34;

#[test]
#[expect(clippy::print_stdout, reason = "the totals, for a run with --nocapture")]
fn a_thousand_random_picks_stay_physical() {
    let objects = catalog();
    assert_eq!(objects.len(), 30);
    let settings = TrialSettings::default();
    // Grasp heights from one scan of each object, as a session with seed 99 would see it.
    let models: Vec<_> = objects.iter().map(|o| perceived_model(o, 99).unwrap()).collect();
    let jobs: Vec<(usize, GraspCell, u64)> = (0..objects.len())
        .flat_map(|o| {
            let mut rng = Pcg64Mcg::seed_from_u64(derive_seed(99, o as u64, 0));
            (0..PER_OBJECT)
                .map(|_| {
                    let g = GraspCell::new(rng.random_range(3..=17), rng.random_range(3..=17), rng.random_range(0..4))
                        .unwrap();
                    (o, g, rng.random::<u64>())
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let half = jobs.len() / 2;
    let (a, b) = jobs.split_at(half);
    let check = |part: &[(usize, GraspCell, u64)]| {
        let mut successes = 0;
        for (o, g, seed) in part {
            let object = &objects[*o];
            let r = pick(object, *g, models[*o].height_m(g.ix, g.iy), &settings, *seed, true).unwrap();
            let what = format!("{} arm {} seed {seed}", object.id, g.arm());
            let frames = r.poses.as_ref().unwrap();
            for f in frames {
                let all = [f.palm, f.fingers[0], f.fingers[1], f.object];
                assert!(
                    all.iter().all(|p| p.position_m.iter().chain(&p.quaternion).all(|v| v.is_finite())),
                    "NaN pose: {what}"
                );
            }
            // A dropped object's impact may briefly penetrate the table by up to a centimetre (stiff but
            // not rigid contacts at 240 Hz); at rest it must be back on the surface.
            assert!(r.lowest_object_m > -0.02, "{what}: object sank {} m into the table", r.lowest_object_m);
            assert!(r.rest_bottom_m > -0.003, "{what}: object rests {} m inside the table", r.rest_bottom_m);
            assert!(r.max_finger_drift_m < 0.005, "{what}: finger left its joint axis by {} m", r.max_finger_drift_m);
            // A miss ends once the fingers have shut on nothing (the early exit): after the settle, the
            // descent and part of the close, about half a second at the least.
            assert!(r.simulated_s > 0.3 && r.simulated_s < 6.0, "{what}: simulated {} s", r.simulated_s);
            assert!(
                r.displacement_m.is_finite() && r.displacement_m < 1.0,
                "{what}: object flew {} m",
                r.displacement_m
            );
            successes += r.success as usize;
        }
        successes
    };
    let (sa, sb) = std::thread::scope(|s| {
        let ha = s.spawn(|| check(a));
        let hb = s.spawn(|| check(b));
        (ha.join().unwrap(), hb.join().unwrap())
    });
    println!("soak: {} trials, {} successes", jobs.len(), sa + sb);
}
