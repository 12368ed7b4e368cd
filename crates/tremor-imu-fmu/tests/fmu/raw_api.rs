//! The C ABI of the built FMUs (loaded with the `fmi` crate's importers and bindings), for both
//! FMI versions: FMU state, independent instances, reset/terminate/free, and every bad-input
//! case with its status and logged message.

use std::ffi::c_void;
use testkit::*;

fn for_all(f: impl Fn(&Fmu)) {
    for fmi in [2u8, 3] {
        for model in MODELS {
            f(&Fmu::load(fmi, model));
        }
    }
}

/// Run `n` 1-ms steps from step `k0`, inputs of the scenario at each step start.
fn run(inst: &Inst, k0: u64, n: u64) -> Vec<Vec<f64>> {
    let model = inst.fmu.model.as_str();
    let in_vr = vrs(&inst.fmu.vars, &input_names(model));
    let out_vr = vrs(&inst.fmu.vars, &output_names(model));
    let mut readings = estimator_readings();
    (k0..k0 + n)
        .map(|k| {
            assert_eq!(inst.set_real(&in_vr, &inputs(model, k * 10, &mut readings)), OK);
            assert_eq!(inst.do_step(k as f64 * 1e-3, 1e-3), OK, "{:?}", take_log());
            inst.reals(&out_vr)
        })
        .collect()
}

/// TremorImu's attitude input, [w, x, y, z].
fn attitude_vrs(fmu: &Fmu) -> [u32; 4] {
    ["w", "x", "y", "z"].map(|c| fmu.vr(&format!("body.attitude_wb.{c}")))
}

fn started<'a>(fmu: &'a Fmu, name: &str, seed: u64) -> Inst<'a> {
    let inst = fmu.instantiate(name, false);
    if fmu.model == "TremorImu" {
        assert_eq!(inst.set_seed(seed), OK);
    }
    assert_eq!(inst.enter_init(0.0), OK);
    let mut readings = estimator_readings();
    let in_vr = vrs(&fmu.vars, &input_names(&fmu.model));
    assert_eq!(inst.set_real(&in_vr, &inputs(&fmu.model, 0, &mut readings)), OK);
    assert_eq!(inst.exit_init(), OK);
    inst
}

fn same(a: &[Vec<f64>], b: &[Vec<f64>], what: &str) {
    assert_eq!(a.len(), b.len());
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert_eq!(bits(x), bits(y), "{what}: step {i}");
    }
}

#[test]
fn state_restore_and_deserialise_into_a_fresh_instance_continue_bit_identically() {
    for_all(|fmu| {
        let a = started(fmu, "a", 5);
        run(&a, 0, 30);
        let mut s: *mut c_void = std::ptr::null_mut();
        assert_eq!(a.get_state(&mut s), OK);
        let blob = a.serialize(s);
        let straight = run(&a, 30, 30);
        // In place.
        assert_eq!(a.set_state(s), OK);
        same(&straight, &run(&a, 30, 30), "SetFMUState in place");
        // Overwrite an existing state (GetFMUState with a non-null pointer), then free it.
        let s_before = s;
        assert_eq!(a.get_state(&mut s), OK);
        assert_eq!(s, s_before);
        assert_eq!(a.free_state(&mut s), OK);
        assert!(s.is_null());
        // Deserialised into a fresh instance that was only instantiated.
        let b = fmu.instantiate("b", false);
        let mut t: *mut c_void = std::ptr::null_mut();
        assert_eq!(b.deserialize(&blob, &mut t), OK, "{:?}", take_log());
        assert_eq!(b.set_state(t), OK, "{:?}", take_log());
        same(&straight, &run(&b, 30, 30), "deserialised into a fresh instance");
        // And the serialised form of the restored state is the same blob.
        assert_eq!(b.serialize(t), blob);
    });
}

/// Run `n` 1-ms steps from step 0 with the scenario's inputs, estimator readings offset by
/// `variant` mm/s^2 (so that estimator runs differ like TremorImu's seeds do).
fn run_variant(inst: &Inst, n: u64, variant: u64) -> Vec<Vec<f64>> {
    let model = inst.fmu.model.as_str();
    let in_vr = vrs(&inst.fmu.vars, &input_names(model));
    let out_vr = vrs(&inst.fmu.vars, &output_names(model));
    let mut readings = estimator_readings();
    (0..n)
        .map(|k| {
            let mut u = inputs(model, k * 10, &mut readings);
            if model != "TremorImu" {
                u.iter_mut().for_each(|x| *x += 1e-3 * variant as f64);
            }
            assert_eq!(inst.set_real(&in_vr, &u), OK);
            assert_eq!(inst.do_step(k as f64 * 1e-3, 1e-3), OK, "{:?}", take_log());
            inst.reals(&out_vr)
        })
        .collect()
}

/// Started with seed `variant` (TremorImu); the estimator's variants differ from step 1 on.
fn started_variant<'a>(fmu: &'a Fmu, name: &str, variant: u64) -> Inst<'a> {
    started(fmu, name, variant)
}

/// Instances side by side in one thread, and on threads, of both versions and both models:
/// bit-identical to each instance stepped alone.
#[test]
fn two_instances_side_by_side_and_on_threads_are_independent() {
    let fmus: Vec<Fmu> = [2u8, 3].iter().flat_map(|&v| MODELS.map(|m| Fmu::load(v, m))).collect();
    // Alone: two variants per FMU.
    let alone: Vec<[Vec<Vec<f64>>; 2]> = fmus
        .iter()
        .map(|fmu| [1u64, 2].map(|v| run_variant(&started_variant(fmu, "alone", v), 40, v)))
        .collect();
    for (fmu, a) in fmus.iter().zip(&alone) {
        assert_ne!(bits(&a[0][39]), bits(&a[1][39]), "{}: the variants differ", fmu.model);
        // Interleaved in one thread.
        let (x, y) = (started_variant(fmu, "x", 1), started_variant(fmu, "y", 2));
        let in_vr = vrs(&fmu.vars, &input_names(&fmu.model));
        let out_vr = vrs(&fmu.vars, &output_names(&fmu.model));
        let mut readings = estimator_readings();
        for k in 0..40u64 {
            let u = inputs(&fmu.model, k * 10, &mut readings);
            for (inst, v, want) in [(&x, 1u64, &a[0]), (&y, 2, &a[1])] {
                let mut u = u.clone();
                if fmu.model != "TremorImu" {
                    u.iter_mut().for_each(|z| *z += 1e-3 * v as f64);
                }
                assert_eq!(inst.set_real(&in_vr, &u), OK);
                assert_eq!(inst.do_step(k as f64 * 1e-3, 1e-3), OK);
                assert_eq!(
                    bits(&inst.reals(&out_vr)),
                    bits(&want[k as usize]),
                    "interleaved {} step {k}",
                    fmu.model
                );
            }
        }
    }
    // All four FMUs at once, two variants each, on eight threads sharing the loaded libraries.
    std::thread::scope(|sc| {
        let handles: Vec<_> = (0..8usize)
            .map(|t| {
                let fmu = &fmus[t % 4];
                let v = 1 + (t / 4) as u64;
                (
                    t,
                    sc.spawn(move || run_variant(&started_variant(fmu, &format!("thread{t}"), v), 40, v)),
                )
            })
            .collect();
        for (t, h) in handles {
            let fmu = &fmus[t % 4];
            same(
                &alone[t % 4][t / 4],
                &h.join().unwrap(),
                &format!("FMI {} {} on thread {t}", fmu.fmi, fmu.model),
            );
        }
    });
}

#[test]
fn reset_terminate_and_free_can_be_repeated() {
    for_all(|fmu| {
        let i = started(fmu, "r", 3);
        let first = run(&i, 0, 20);
        assert_eq!(i.terminate(), OK);
        take_log();
        assert_eq!(i.terminate(), ERROR);
        assert_logged("Illegal call sequence");
        // Values stay readable after Terminate.
        assert_eq!(i.get_real(&[fmu.vr("sample_period")]).0, OK);
        for _ in 0..2 {
            assert_eq!(i.reset(), OK);
            assert_eq!(i.reset(), OK);
            if fmu.model == "TremorImu" {
                assert_eq!(i.set_seed(3), OK);
            }
            assert_eq!(i.enter_init(0.0), OK);
            let mut r = estimator_readings();
            let in_vr = vrs(&fmu.vars, &input_names(&fmu.model));
            assert_eq!(i.set_real(&in_vr, &inputs(&fmu.model, 0, &mut r)), OK);
            assert_eq!(i.exit_init(), OK);
            same(&first, &run(&i, 0, 20), "after reset");
        }
        // Many instantiate / free cycles.
        for n in 0..50 {
            drop(started(fmu, &format!("cycle{n}"), n));
        }
    });
}

#[test]
fn bad_calls_return_an_error_with_a_message_and_leave_the_instance_usable() {
    for_all(|fmu| {
        let v = |n: &str| fmu.vr(n);
        let first_input = if fmu.model == "TremorImu" {
            "body.acceleration_w.x"
        } else {
            "readings.a1x"
        };
        let i = fmu.instantiate("bad", false);
        take_log();

        // Wrong state: doStep before initialisation, ExitInitializationMode before Enter.
        assert_eq!(i.do_step(0.0, 1e-3), ERROR);
        assert_logged("Illegal call sequence");
        assert_eq!(i.exit_init(), ERROR);
        assert_logged("Illegal call sequence");

        // NaN / Inf for a parameter and an input.
        assert_eq!(i.set_real(&[v("sample_period")], &[f64::INFINITY]), ERROR);
        assert_logged("is not finite");
        // (NaN is a missing sample for the estimator's readings: Inf is tested instead.)
        assert_eq!(i.set_real(&[v(first_input)], &[f64::NEG_INFINITY]), ERROR);
        assert_logged("is not finite");
        // Invalid value reference, wrong type.
        assert_eq!(i.set_real(&[9999], &[1.0]), ERROR);
        assert_logged("invalid value reference 9999");
        assert_eq!(i.set_real(&[v("estimator.omega_variant")], &[1.0]), ERROR);
        assert_logged("is of type");
        // Enumeration items and seeds are checked.
        let ov = [v("estimator.omega_variant")];
        let (bad_item, good_item) = unsafe {
            match &fmu.b {
                Binding::V2(_, b) => (
                    b.fmi2SetInteger(i.ptr, ov.as_ptr(), 1, &7),
                    b.fmi2SetInteger(i.ptr, ov.as_ptr(), 1, &2),
                ),
                Binding::V3(_, b) => (
                    b.fmi3SetInt64(i.ptr, ov.as_ptr(), 1, &7, 1),
                    b.fmi3SetInt64(i.ptr, ov.as_ptr(), 1, &2, 1),
                ),
            }
        };
        assert_eq!(bad_item, ERROR);
        assert_logged("7 is not an item of enumeration OmegaVariant");
        assert_eq!(good_item, OK);
        if let (Binding::V2(_, b), "TremorImu") = (&fmu.b, fmu.model.as_str()) {
            assert_eq!(
                unsafe { b.fmi2SetInteger(i.ptr, [v("sensor.seed")].as_ptr(), 1, &-1) },
                ERROR
            );
            assert_logged("the seed must be >= 0");
        }
        assert_eq!(i.reset(), OK);
        // An output cannot be set.
        assert_eq!(i.set_real(&[v("estimate.tip_displacement_w.x")], &[1.0]), ERROR);
        assert_logged("is an output");

        // Invalid parameter combination: rejected at ExitInitializationMode, named, and the
        // instance stays in Initialization Mode so the parameters can be fixed.
        let p = ["geometry.p3.x", "geometry.p3.y", "geometry.p3.z"].map(v);
        assert_eq!(i.set_real(&p, &[0.0, 0.0, 0.0]), OK);
        assert_eq!(
            i.set_real(
                &[
                    v("geometry.p1.x"),
                    v("geometry.p1.y"),
                    v("geometry.p2.x"),
                    v("geometry.p2.y")
                ],
                &[0.0, 0.0, 0.0, 0.0]
            ),
            OK
        );
        assert_eq!(i.set_real(&[v("geometry.p2.z")], &[0.05]), OK);
        assert_eq!(i.set_real(&[v("geometry.p3.z")], &[0.1]), OK);
        assert_eq!(i.enter_init(0.0), OK);
        assert_eq!(i.exit_init(), ERROR);
        assert_logged("singular");
        assert_eq!(i.reset(), OK); // back to the start values
        assert_eq!(i.enter_init(0.0), OK);
        assert_eq!(i.set_real(&[v("estimator.band_pass.lowpass")], &[900.0]), OK);
        assert_eq!(i.exit_init(), ERROR);
        assert_logged("Nyquist");
        assert_eq!(i.set_real(&[v("estimator.band_pass.lowpass")], &[40.0]), OK);
        if fmu.model == "TremorImu" {
            // A zero attitude quaternion input is an error at initialisation ...
            let q = attitude_vrs(fmu);
            assert_eq!(i.set_real(&q, &[0.0; 4]), OK);
            assert_eq!(i.exit_init(), ERROR);
            assert_logged("not a valid attitude quaternion");
            // ... and a non-unit one is normalised.
            assert_eq!(i.set_real(&q, &[2.0, 0.0, 0.0, 0.0]), OK);
        }
        assert_eq!(i.exit_init(), OK, "{:?}", take_log());

        // A fixed parameter cannot change after initialisation.
        assert_eq!(i.set_real(&[v("sample_period")], &[2e-3]), ERROR);
        assert_logged("fixed parameter");

        // Step sizes and communication points.
        for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            assert_eq!(i.do_step(0.0, h), ERROR);
            assert_logged("must be positive and finite");
        }
        assert_eq!(i.do_step(0.5, 1e-3), ERROR);
        assert_logged("differs from the FMU's time");
        assert_eq!(i.do_step(0.0, 1e6), ERROR);
        assert_logged("more than the limit");
        if fmu.model == "TremorImu" {
            let q = attitude_vrs(fmu);
            // A near-zero (but not zero) quaternion is an error in a step; the zero one is held
            // (`zero_attitude_input_in_a_step_holds_the_last_valid_attitude_with_a_warning`).
            assert_eq!(i.set_real(&q, &[0.0, 0.0, 1e-12, 0.0]), OK);
            assert_eq!(i.do_step(0.0, 1e-3), ERROR);
            assert_logged("not a valid attitude quaternion");
            assert_eq!(i.set_real(&q, &[1.0, 0.0, 0.0, 0.0]), OK);
        }

        // Rejected calls changed nothing: the input still has its previous value.
        assert_eq!(i.set_real(&[v(first_input)], &[0.25]), OK);
        assert_eq!(
            i.set_real(&[v(first_input), v(first_input)], &[0.5, f64::INFINITY]),
            ERROR
        );
        assert_logged("is not finite");
        assert_eq!(i.reals(&[v(first_input)]), vec![0.25]);

        null_pointers_and_unsupported_calls(fmu, &i, v(first_input));

        // After all that the instance still steps normally.
        assert_eq!(i.do_step(0.0, 1e-3), OK, "{:?}", take_log());
        assert_eq!(i.do_step(1e-3, 0.5e-3), OK);
    });
}

/// The null-pointer, wrong-count and unsupported calls of `i` (an instance of `fmu` in Step
/// Mode): each is an error with its message, or the status the standard gives.
fn null_pointers_and_unsupported_calls(fmu: &Fmu, i: &Inst, first_input: u32) {
    let vr0 = [first_input];
    let null_status = unsafe {
        match &fmu.b {
            Binding::V2(_, b) => b.fmi2GetReal(i.ptr, vr0.as_ptr(), 1, std::ptr::null_mut()),
            Binding::V3(_, b) => b.fmi3GetFloat64(i.ptr, std::ptr::null(), 1, std::ptr::null_mut(), 1),
        }
    };
    assert_eq!(null_status, ERROR);
    assert_logged("null pointer");
    let null_instance = unsafe {
        match &fmu.b {
            Binding::V2(_, b) => b.fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0),
            Binding::V3(_, b) => b.fmi3Terminate(std::ptr::null_mut()),
        }
    };
    assert_eq!(null_instance, ERROR);
    if let Binding::V3(_, b) = &fmu.b {
        // Wrong nValues, null output arguments of fmi3DoStep, types without variables.
        let mut out = [0.0; 2];
        let s = unsafe { b.fmi3GetFloat64(i.ptr, vr0.as_ptr(), 1, out.as_mut_ptr(), 2) };
        assert_eq!(s, ERROR);
        assert_logged("nValues = 2");
        let mut e = false;
        let s = unsafe { b.fmi3DoStep(i.ptr, 0.0, 1e-3, true, &mut e, &mut e, &mut e, std::ptr::null_mut()) };
        assert_eq!(s, ERROR);
        assert_logged("lastSuccessfulTime is a null pointer");
        let mut x = [0i32; 1];
        assert_eq!(
            unsafe { b.fmi3GetInt32(i.ptr, vr0.as_ptr(), 1, x.as_mut_ptr(), 1) },
            ERROR
        );
        assert_logged("not Int32");
        assert_eq!(
            unsafe { b.fmi3GetInt32(i.ptr, std::ptr::null(), 0, x.as_mut_ptr(), 0) },
            OK
        );
        assert_eq!(
            unsafe { b.fmi3GetClock(i.ptr, std::ptr::null(), 0, std::ptr::null_mut()) },
            OK
        );
        let mut c = [false];
        assert_eq!(unsafe { b.fmi3GetClock(i.ptr, vr0.as_ptr(), 1, c.as_mut_ptr()) }, ERROR);
        assert_logged("not a clock");
        assert_eq!(unsafe { b.fmi3EnterConfigurationMode(i.ptr) }, ERROR);
        assert_logged("structural parameters");
        assert_eq!(
            unsafe { b.fmi3UpdateDiscreteStates(i.ptr, &mut e, &mut e, &mut e, &mut e, &mut e, &mut 0.0) },
            ERROR
        );
        assert_logged("Illegal call sequence");
        assert_eq!(unsafe { b.fmi3EnterContinuousTimeMode(i.ptr) }, ERROR);
        assert_logged("Model Exchange");
    }
    if let Binding::V2(_, b) = &fmu.b {
        assert_eq!(unsafe { b.fmi2CancelStep(i.ptr) }, ERROR);
        assert_logged("no step to cancel");
        let mut d = [0.0];
        let s = unsafe {
            b.fmi2GetDirectionalDerivative(i.ptr, vr0.as_ptr(), 1, vr0.as_ptr(), 1, d.as_ptr(), d.as_mut_ptr())
        };
        assert_eq!(s, ERROR);
        assert_logged("not supported");
        let s = unsafe { b.fmi2GetRealOutputDerivatives(i.ptr, vr0.as_ptr(), 1, [1].as_ptr(), d.as_mut_ptr()) };
        assert_eq!(s, ERROR);
        assert_logged("maxOutputDerivativeOrder = 0");
        let mut st = 0;
        assert_eq!(
            unsafe { b.fmi2GetStatus(i.ptr, fmi_sys::fmi2::fmi2StatusKind_fmi2DoStepStatus, &mut st) },
            DISCARD
        );
        let mut t = -1.0;
        assert_eq!(
            unsafe { b.fmi2GetRealStatus(i.ptr, fmi_sys::fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) },
            OK
        );
        assert_eq!(t, 0.0);
        assert_eq!(unsafe { b.fmi2EnterEventMode(i.ptr) }, ERROR);
        assert_logged("Model Exchange");
    }
}

/// FMPy's SSP master writes 0.0 into every connected input before the first step: TremorImu
/// holds the last valid attitude through such a step (Warning, logged once per step up to a
/// limit) and takes the same samples as with that attitude as input, bit for bit.
#[test]
fn zero_attitude_input_in_a_step_holds_the_last_valid_attitude_with_a_warning() {
    for fmi in [2u8, 3] {
        let imu = Fmu::load(fmi, "TremorImu");
        let q = attitude_vrs(&imu);
        let tilted = [0.9659258262890683, 0.25881904510252074, 0.0, 0.0]; // 30 deg about X_W
        let readings: Vec<u32> = ["a1x", "a1z", "a2y", "a2z", "a3x", "a3y"]
            .map(|c| imu.vr(&format!("readings.{c}")))
            .to_vec();
        let in_vr = vrs(&imu.vars, &input_names("TremorImu"));
        let [a, b] = ["held", "given"].map(|n| {
            let i = imu.instantiate(n, true);
            assert_eq!(i.set_seed(7), OK);
            assert_eq!(i.enter_init(0.0), OK);
            assert_eq!(
                i.set_real(&in_vr, &inputs("TremorImu", 0, &mut estimator_readings())),
                OK
            );
            assert_eq!(i.exit_init(), OK);
            assert_eq!(i.set_real(&q, &tilted), OK);
            assert_eq!(i.do_step(0.0, 1e-3), OK);
            i
        });
        take_log();
        assert_eq!(a.set_real(&q, &[0.0; 4]), OK);
        for k in 1..4 {
            let t = k as f64 * 1e-3;
            assert_eq!(a.do_step(t, 1e-3), WARNING, "FMI {fmi}");
            assert_logged("holding the last valid attitude [0.9659258262890683, 0.25881904510252074, 0, 0]");
            assert_eq!(b.do_step(t, 1e-3), OK);
            assert_eq!(
                bits(&a.reals(&readings)),
                bits(&b.reals(&readings)),
                "FMI {fmi}, step {k}"
            );
        }
        // A valid input is used again at once.
        assert_eq!(a.set_real(&q, &[1.0, 0.0, 0.0, 0.0]), OK);
        assert_eq!(b.set_real(&q, &[1.0, 0.0, 0.0, 0.0]), OK);
        assert_eq!(a.do_step(4e-3, 1e-3), OK);
        assert_eq!(b.do_step(4e-3, 1e-3), OK);
        assert_eq!(bits(&a.reals(&readings)), bits(&b.reals(&readings)), "FMI {fmi}");
    }
}

#[test]
fn bad_state_blobs_are_rejected_with_a_reason() {
    for fmi in [2u8, 3] {
        let imu = Fmu::load(fmi, "TremorImu");
        let est = Fmu::load(fmi, "TremorImuEstimator");
        let other_version = Fmu::load(5 - fmi, "TremorImu");
        let a = started(&imu, "a", 1);
        run(&a, 0, 3);
        let mut s = std::ptr::null_mut();
        assert_eq!(a.get_state(&mut s), OK);
        let blob = a.serialize(s);
        let e = started(&est, "e", 0);
        let mut es = std::ptr::null_mut();
        assert_eq!(e.get_state(&mut es), OK);
        let est_blob = e.serialize(es);
        let o = started(&other_version, "o", 1);
        let mut os = std::ptr::null_mut();
        assert_eq!(o.get_state(&mut os), OK);
        let other_blob = o.serialize(os);

        let fresh = imu.instantiate("fresh", false);
        take_log();
        let mut t = std::ptr::null_mut();
        let mut bad = blob.clone();
        bad[0] ^= 0xff;
        assert_eq!(fresh.deserialize(&bad, &mut t), ERROR);
        assert_logged("wrong magic");
        let mut bad = blob.clone();
        bad[8] = 9;
        assert_eq!(fresh.deserialize(&bad, &mut t), ERROR);
        assert_logged("format version 9");
        assert_eq!(fresh.deserialize(&est_blob, &mut t), ERROR);
        assert_logged("of model 'TremorImuEstimator'");
        assert_eq!(fresh.deserialize(&other_blob, &mut t), ERROR);
        assert_logged(&format!("FMI {}.0 instance", 5 - fmi));
        assert_eq!(fresh.deserialize(&blob[..blob.len() - 1], &mut t), ERROR);
        assert_logged("length mismatch");
        assert_eq!(fresh.deserialize(&blob[..20], &mut t), ERROR);
        assert_logged("truncated");
        let mut bad = blob.clone();
        let n = bad.len();
        bad[n - 10] ^= 0x01;
        assert_eq!(fresh.deserialize(&bad, &mut t), ERROR);
        assert_logged("checksum mismatch");
        let mut tok = blob.clone();
        let pos = tok.windows(9).position(|w| w == b"TremorImu").unwrap() + 11; // into the token
        tok[pos] = if tok[pos] == b'0' { b'1' } else { b'0' };
        assert_eq!(fresh.deserialize(&tok, &mut t), ERROR);
        assert_logged("another version of TremorImu");
        assert!(t.is_null());
        // A state of another instance is not accepted by SetFMUState.
        assert_eq!(fresh.set_state(s), ERROR);
        assert_logged("not created by this instance");
        // The good one still works.
        assert_eq!(fresh.deserialize(&blob, &mut t), OK);
        assert_eq!(fresh.set_state(t), OK);
    }
}

#[test]
fn unknown_instantiation_token_is_rejected() {
    for fmi in [2u8, 3] {
        let fmu = Fmu::load(fmi, "TremorImu");
        take_log();
        assert!(fmu.instantiate_with("x", c"{not-a-token}", false).is_none());
        assert_logged("unknown instantiation token / GUID '{not-a-token}'");
        // The other model's token selects the other model from the same binary.
        let other = table("TremorImuEstimator");
        let tok = std::ffi::CString::new(tremor_imu_fmu::variables::instantiation_token(
            "TremorImuEstimator",
            &other,
        ))
        .unwrap();
        let i = fmu
            .instantiate_with("y", &tok, true)
            .expect("same binary serves both models");
        assert_logged("instantiated model TremorImuEstimator");
        drop(i);
    }
}

#[test]
fn logging_honours_set_debug_logging() {
    for fmi in [2u8, 3] {
        let fmu = Fmu::load(fmi, "TremorImu");
        // loggingOn = false: errors are reported, events are not.
        take_log();
        let i = fmu.instantiate("quiet", false);
        assert_eq!(i.enter_init(0.0), OK);
        let l = take_log();
        assert!(l.is_empty(), "{l:?}");
        assert_eq!(i.do_step(0.0, 1e-3), ERROR);
        assert_logged("Illegal call sequence");
        // Everything off.
        assert_eq!(i.set_debug_logging(false, &[]), OK);
        assert_eq!(i.do_step(0.0, 1e-3), ERROR);
        assert!(take_log().is_empty(), "logging was switched off");
        // Only events.
        assert_eq!(i.set_debug_logging(true, &[c"logEvents"]), OK);
        assert_eq!(i.exit_init(), OK);
        assert_logged("initialised; sample 0 taken");
        assert_eq!(i.do_step(0.5, 1e-3), ERROR);
        assert!(take_log().is_empty(), "logStatusError is off");
        assert_eq!(i.set_debug_logging(true, &[c"logAll"]), OK);
        assert_eq!(i.set_debug_logging(true, &[c"logNonsense"]), ERROR);
        assert_logged("unknown log category 'logNonsense'");
        // loggingOn = true at instantiation: events too.
        let j = fmu.instantiate("loud", true);
        assert_logged("instantiated model TremorImu");
        drop(j);
    }
}

#[test]
fn fmi3_event_mode_when_requested() {
    let fmu = Fmu::load(3, "TremorImu");
    let Binding::V3(_, b) = &fmu.b else { unreachable!() };
    unsafe {
        let mut a = instantiate::Args::new(c"ev", &fmu.token, c"/tmp", false);
        a.event_mode = true;
        let p = instantiate::cs3(*b.fmi3InstantiateCoSimulation.as_ref().unwrap(), a, None);
        assert!(!p.is_null());
        assert_eq!(b.fmi3EnterInitializationMode(p, false, 0.0, 0.0, false, 0.0), OK);
        assert_eq!(b.fmi3ExitInitializationMode(p), OK);
        let (mut a, mut c, mut d, mut e, mut f, mut t) = (true, true, true, true, true, 1.0);
        assert_eq!(b.fmi3DoStep(p, 0.0, 1e-3, true, &mut a, &mut c, &mut d, &mut t), ERROR);
        assert_eq!(
            b.fmi3UpdateDiscreteStates(p, &mut a, &mut c, &mut d, &mut e, &mut f, &mut t),
            OK
        );
        assert!(!a && !c && !d && !e && !f);
        assert_eq!(b.fmi3EnterStepMode(p), OK);
        assert_eq!(b.fmi3DoStep(p, 0.0, 1e-3, true, &mut a, &mut c, &mut d, &mut t), OK);
        assert_eq!(t, 1e-3);
        assert_eq!(b.fmi3EnterEventMode(p), OK);
        assert_eq!(b.fmi3EnterStepMode(p), OK);
        assert_eq!(b.fmi3Terminate(p), OK);
        b.fmi3FreeInstance(p);
        // Model Exchange and Scheduled Execution are refused.
        let me = b.fmi3InstantiateModelExchange(
            c"me".as_ptr(),
            fmu.token.as_ptr(),
            c"".as_ptr(),
            false,
            false,
            std::ptr::null_mut(),
            None,
        );
        assert!(me.is_null());
    }
}
