//! One call of a case ([`Case::run`]): the call into the C ABI and the oracle's expectation.

use super::*;

impl Case {
    pub(super) fn run(&mut self, op: &Op) -> Result<(), TestCaseError> {
        match op.clone() {
            Op::Instantiate {
                v3,
                estimator,
                tok,
                name_null,
                null_functions,
                null_logger,
                logging_on,
                event_mode,
                me,
            } => self.instantiate(
                op,
                v3,
                estimator,
                tok,
                name_null,
                null_functions,
                null_logger,
                logging_on,
                event_mode,
                me,
            )?,
            Op::Free(i) => {
                let Some(k) = self.pick(i) else { return Ok(()) };
                let l = self.lives.swap_remove(k);
                free_instance(&l);
                take_log();
            }
            Op::Setup(i, start, stop_defined, stop) => self.setup(i, start, stop_defined, stop)?,
            Op::EnterInit(i, start, stop_defined, stop) => self.enter_init(i, start, stop_defined, stop)?,
            Op::ExitInit(i) => self.exit_init(i)?,
            Op::EnterEvent(i) | Op::EnterStep(i) | Op::UpdateDiscrete(i, _) => {
                let Some(k) = self.pick(i) else { return Ok(()) };
                let l = &self.lives[k];
                if !l.v3 {
                    return Ok(());
                }
                count();
                let null = matches!(op, Op::UpdateDiscrete(_, true));
                let (s, f, name) = unsafe {
                    match op {
                        Op::EnterEvent(_) => (f3::fmi3EnterEventMode(l.ptr), F::EnterEvent, "fmi3EnterEventMode"),
                        Op::EnterStep(_) => (f3::fmi3EnterStepMode(l.ptr), F::EnterStep, "fmi3EnterStepMode"),
                        _ => {
                            let (mut a, mut b, mut c, mut d, mut e, mut t) = (true, true, true, true, true, 1.0);
                            let pa: *mut bool = if null { std::ptr::null_mut() } else { &mut a };
                            let s = f3::fmi3UpdateDiscreteStates(l.ptr, pa, &mut b, &mut c, &mut d, &mut e, &mut t);
                            if s == OK {
                                prop_assert!(!a && !b && !c && !d && !e, "UpdateDiscreteStates reports no events");
                            }
                            (s, F::UpdateDiscrete, "fmi3UpdateDiscreteStates")
                        }
                    }
                };
                let legal = legal(f, l.o.st, true) && (f != F::EnterEvent || l.event_mode_used);
                check(if legal && !null { Exp::Ok } else { Exp::Err }, s, name)?;
                if legal && !null {
                    self.lives[k].o.st = if f == F::EnterStep { St::Step } else { St::Event };
                }
                self.check_live(k, s, name, !legal)?;
            }
            Op::Terminate(i) => {
                let Some(k) = self.pick(i) else { return Ok(()) };
                let l = &self.lives[k];
                let s = terminate(l);
                let legal = legal(F::Terminate, l.o.st, l.v3);
                check(if legal { Exp::Ok } else { Exp::Err }, s, "Terminate")?;
                if legal {
                    self.lives[k].o.st = St::Terminated;
                }
                self.check_live(k, s, "Terminate", !legal)?;
            }
            Op::Reset(i) => {
                let Some(k) = self.pick(i) else { return Ok(()) };
                let s = reset(&self.lives[k]);
                check(Exp::Ok, s, "Reset")?;
                let l = &mut self.lives[k];
                l.o = Live::fresh_snap(&l.vars);
                self.check_live(k, s, "Reset", false)?;
            }
            Op::SetReal {
                i,
                vrs,
                vals,
                n_delta,
                null_vr,
                null_vals,
            } => self.set_real(i, vrs, vals, n_delta, null_vr, null_vals)?,
            Op::SetInt { i, ty, vrs, vals } => self.set_int(i, ty, vrs, vals)?,
            Op::SetBool { i, vrs, vals } => self.set_bool(i, vrs, vals)?,
            Op::Get {
                i,
                ty,
                vrs,
                n_delta,
                null_vals,
            } => self.get(i, ty, vrs, n_delta, null_vals)?,
            Op::DoStep { i, t_off, h, null_out } => self.do_step(i, t_off, h, null_out)?,
            Op::GetState(i, overwrite) => self.get_state(i, overwrite)?,
            Op::SetState(i, sel) => self.set_state(i, sel)?,
            Op::FreeState(i, sel, null_arg) => self.free_state(i, sel, null_arg)?,
            Op::Serialize(i, sidx, short) => self.serialize(i, sidx, short)?,
            Op::Deserialize(i, b, m, null_arg) => self.deserialize(i, b, m, null_arg)?,
            Op::DebugLogging(i, on, cats) => self.debug_logging(i, on, cats)?,
            Op::Continuation(i) => {
                let Some(k) = self.pick(i) else { return Ok(()) };
                self.continuation(k)?;
            }
            Op::Misc(i, w) => {
                let Some(k) = self.pick(i) else { return Ok(()) };
                self.misc(k, w)?;
            }
            Op::Advance(i, h) => self.advance(i, h)?,
        }
        Ok(())
    }

    /// [`Op::Instantiate`].
    #[allow(clippy::too_many_arguments)]
    fn instantiate(
        &mut self,
        op: &Op,
        v3: bool,
        estimator: bool,
        tok: Tok,
        name_null: bool,
        null_functions: bool,
        null_logger: bool,
        logging_on: bool,
        event_mode: bool,
        me: bool,
    ) -> Result<(), TestCaseError> {
        if self.lives.len() >= MAX_LIVE {
            return Ok(());
        }
        let model = if estimator { "TremorImuEstimator" } else { "TremorImu" };
        let (live, valid) = instantiate(
            v3,
            model,
            tok,
            name_null,
            null_functions,
            null_logger,
            logging_on,
            event_mode,
            me,
        );
        take_log();
        prop_assert_eq!(live.is_some(), valid, "instantiate {:?}", op);
        if let Some(l) = live {
            self.lives.push(l);
            self.check_wellformed(self.lives.len() - 1)?;
        }
        Ok(())
    }

    /// [`Op::SetReal`].
    fn set_real(
        &mut self,
        i: u8,
        vrs: Vec<VrSel>,
        vals: Vec<RealSel>,
        n_delta: i8,
        null_vr: bool,
        null_vals: bool,
    ) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let l = &self.lives[k];
        let vrs: Vec<u32> = vrs.iter().map(|v| v.get(l.vars.len())).collect();
        let vals: Vec<f64> = vals.iter().map(|v| v.get()).collect();
        let n_values = if l.v3 {
            (vrs.len() as i64 + n_delta as i64).max(0) as usize
        } else {
            vrs.len()
        };
        let mut buf = vals.clone();
        buf.resize(n_values.max(vrs.len()), 0.0);
        let s = set_real_raw(l, &vrs, &buf, n_values, null_vr, null_vals);
        let conv: Vec<Option<Scalar>> = vrs
            .iter()
            .zip(&vals)
            .map(|(&vr, &x)| {
                let v = l.vars.get(vr as usize)?;
                (v.kind == Kind::Real && real_ok(v, x)).then_some(Scalar::Real(x))
            })
            .collect();
        let bad_args = !vrs.is_empty() && (null_vr || null_vals) || n_values != vrs.len();
        let legal = legal(F::Set, l.o.st, l.v3);
        let (exp, writes) = if !legal || bad_args {
            (Exp::Err, vec![])
        } else {
            expect_set(l, &vrs, &conv)
        };
        let name = if l.v3 { "fmi3SetFloat64" } else { "fmi2SetReal" };
        check(exp, s, name)?;
        if succeeded(s) {
            self.apply_writes(k, writes);
        }
        self.check_live(k, s, name, !legal)?;
        Ok(())
    }

    /// [`Op::SetInt`].
    fn set_int(&mut self, i: u8, ty: IntTy, vrs: Vec<VrSel>, vals: Vec<i64>) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let l = &self.lives[k];
        let ty = match (l.v3, ty) {
            (false, _) => IntTy::Integer2,
            (true, IntTy::Integer2) => IntTy::Int64,
            (true, t) => t,
        };
        let vrs: Vec<u32> = vrs.iter().map(|v| v.get(l.vars.len())).collect();
        count();
        let (s, name) = unsafe {
            match ty {
                IntTy::Integer2 => {
                    let x: Vec<i32> = vals.iter().map(|&x| x as i32).collect();
                    (
                        f2::fmi2SetInteger(l.ptr, vrs.as_ptr(), vrs.len(), x.as_ptr()),
                        "fmi2SetInteger",
                    )
                }
                IntTy::Int64 => (
                    f3::fmi3SetInt64(l.ptr, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len()),
                    "fmi3SetInt64",
                ),
                IntTy::UInt64 => {
                    let x: Vec<u64> = vals.iter().map(|&x| x as u64).collect();
                    (
                        f3::fmi3SetUInt64(l.ptr, vrs.as_ptr(), vrs.len(), x.as_ptr(), x.len()),
                        "fmi3SetUInt64",
                    )
                }
                IntTy::Int32 => {
                    let x: Vec<i32> = vals.iter().map(|&x| x as i32).collect();
                    (
                        f3::fmi3SetInt32(l.ptr, vrs.as_ptr(), vrs.len(), x.as_ptr(), x.len()),
                        "fmi3SetInt32",
                    )
                }
                IntTy::Int8 => {
                    let x: Vec<i8> = vals.iter().map(|&x| x as i8).collect();
                    (
                        f3::fmi3SetInt8(l.ptr, vrs.as_ptr(), vrs.len(), x.as_ptr(), x.len()),
                        "fmi3SetInt8",
                    )
                }
            }
        };
        let conv: Vec<Option<Scalar>> = vrs
            .iter()
            .zip(&vals)
            .map(|(&vr, &x)| {
                let v = l.vars.get(vr as usize)?;
                if !int_kind_matches(ty, v.kind) {
                    return None;
                }
                match (ty, v.kind) {
                    (IntTy::Integer2, Kind::Seed) => ((x as i32) >= 0).then_some(Scalar::U64(x as i32 as u64)),
                    (IntTy::Integer2, Kind::Enum(e)) => e
                        .items
                        .iter()
                        .any(|it| it.1 == (x as i32) as i64)
                        .then_some(Scalar::Int((x as i32) as i64)),
                    (IntTy::Int64, Kind::Enum(e)) => e.items.iter().any(|it| it.1 == x).then_some(Scalar::Int(x)),
                    (IntTy::UInt64, Kind::Seed) => Some(Scalar::U64(x as u64)),
                    (IntTy::Integer2 | IntTy::Int32, _) => ((x as i32) >= 0).then_some(Scalar::Int((x as i32) as i64)),
                    _ => None,
                }
            })
            .collect();
        let legal = legal(F::Set, l.o.st, l.v3);
        let (exp, writes) = if !legal {
            (Exp::Err, vec![])
        } else {
            expect_set(l, &vrs, &conv)
        };
        check(exp, s, name)?;
        if succeeded(s) {
            self.apply_writes(k, writes);
        }
        self.check_live(k, s, name, !legal)?;
        Ok(())
    }

    /// [`Op::SetBool`].
    fn set_bool(&mut self, i: u8, vrs: Vec<VrSel>, vals: Vec<u8>) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let l = &self.lives[k];
        let vrs: Vec<u32> = vrs.iter().map(|v| v.get(l.vars.len())).collect();
        count();
        let s = unsafe {
            if l.v3 {
                // Any byte: the FMU must not assume a valid Rust bool.
                f3::fmi3SetBoolean(l.ptr, vrs.as_ptr(), vrs.len(), vals.as_ptr() as *const bool, vals.len())
            } else {
                let x: Vec<i32> = vals.iter().map(|&b| b as i32).collect();
                f2::fmi2SetBoolean(l.ptr, vrs.as_ptr(), vrs.len(), x.as_ptr())
            }
        };
        let conv: Vec<Option<Scalar>> = vrs
            .iter()
            .zip(&vals)
            .map(|(&vr, &x)| (l.vars.get(vr as usize)?.kind == Kind::Bool).then_some(Scalar::Bool(x != 0)))
            .collect();
        let legal = legal(F::Set, l.o.st, l.v3);
        let (exp, writes) = if !legal {
            (Exp::Err, vec![])
        } else {
            expect_set(l, &vrs, &conv)
        };
        check(exp, s, "SetBoolean")?;
        if succeeded(s) {
            self.apply_writes(k, writes);
        }
        self.check_live(k, s, "SetBoolean", !legal)?;
        Ok(())
    }

    /// [`Op::Get`].
    fn get(&mut self, i: u8, ty: GetTy, vrs: Vec<VrSel>, n_delta: i8, null_vals: bool) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let l = &self.lives[k];
        let vrs: Vec<u32> = vrs.iter().map(|v| v.get(l.vars.len())).collect();
        let n_values = if l.v3 {
            (vrs.len() as i64 + n_delta as i64).max(0) as usize
        } else {
            vrs.len()
        };
        let cap = n_values.max(vrs.len());
        let ty = match (l.v3, ty) {
            (false, GetTy::Int(_)) => GetTy::Int(IntTy::Integer2),
            (false, GetTy::Float32) => GetTy::Str,
            (true, GetTy::Int(IntTy::Integer2)) => GetTy::Int(IntTy::Int64),
            (_, t) => t,
        };
        let mut r = vec![0.0f64; cap];
        let mut i64s = vec![0i64; cap];
        let mut i32s = vec![0i32; cap];
        let mut u64s = vec![0u64; cap];
        let mut bytes = vec![0u8; cap];
        let mut f32s = vec![0f32; cap];
        let mut strs = vec![std::ptr::null::<c_char>(); cap];
        let np = |p: *mut u8| if null_vals { std::ptr::null_mut() } else { p };
        count();
        let (s, name) = unsafe {
            let (vp, n) = (vrs.as_ptr(), vrs.len());
            match (l.v3, ty) {
                (_, GetTy::Real) => (
                    get_real_raw(l, &vrs, &mut r, n_values, null_vals),
                    if l.v3 { "fmi3GetFloat64" } else { "fmi2GetReal" },
                ),
                (false, GetTy::Int(_)) => (
                    f2::fmi2GetInteger(l.ptr, vp, n, np(i32s.as_mut_ptr() as _) as _),
                    "fmi2GetInteger",
                ),
                (false, GetTy::Bool) => (
                    f2::fmi2GetBoolean(l.ptr, vp, n, np(i32s.as_mut_ptr() as _) as _),
                    "fmi2GetBoolean",
                ),
                (false, _) => (
                    f2::fmi2GetString(l.ptr, vp, n, np(strs.as_mut_ptr() as _) as _),
                    "fmi2GetString",
                ),
                (true, GetTy::Int(IntTy::Int64)) => (
                    f3::fmi3GetInt64(l.ptr, vp, n, np(i64s.as_mut_ptr() as _) as _, n_values),
                    "fmi3GetInt64",
                ),
                (true, GetTy::Int(IntTy::UInt64)) => (
                    f3::fmi3GetUInt64(l.ptr, vp, n, np(u64s.as_mut_ptr() as _) as _, n_values),
                    "fmi3GetUInt64",
                ),
                (true, GetTy::Int(IntTy::Int32)) => (
                    f3::fmi3GetInt32(l.ptr, vp, n, np(i32s.as_mut_ptr() as _) as _, n_values),
                    "fmi3GetInt32",
                ),
                (true, GetTy::Int(_)) => (
                    f3::fmi3GetInt8(l.ptr, vp, n, np(bytes.as_mut_ptr()) as _, n_values),
                    "fmi3GetInt8",
                ),
                (true, GetTy::Bool) => (
                    f3::fmi3GetBoolean(l.ptr, vp, n, np(bytes.as_mut_ptr()) as _, n_values),
                    "fmi3GetBoolean",
                ),
                (true, GetTy::Str) => (
                    f3::fmi3GetString(l.ptr, vp, n, np(strs.as_mut_ptr() as _) as _, n_values),
                    "fmi3GetString",
                ),
                (true, GetTy::Float32) => (
                    f3::fmi3GetFloat32(l.ptr, vp, n, np(f32s.as_mut_ptr() as _) as _, n_values),
                    "fmi3GetFloat32",
                ),
            }
        };
        if matches!(ty, GetTy::Real) {
            CALLS.with(|c| c.set(c.get() - 1)); // counted in get_real_raw
        }
        let kinds_ok = vrs.iter().all(|&vr| {
            l.vars.get(vr as usize).is_some_and(|v| match ty {
                GetTy::Real => v.kind == Kind::Real,
                GetTy::Int(t) => int_kind_matches(t, v.kind),
                GetTy::Bool => v.kind == Kind::Bool,
                GetTy::Str | GetTy::Float32 => false,
            })
        });
        let legal = legal(F::Get, l.o.st, l.v3);
        let bad_args = (!vrs.is_empty() && null_vals) || n_values != vrs.len();
        let exp = if legal && !bad_args && kinds_ok {
            l.get_exp(&vrs)
        } else {
            Exp::Err
        };
        check(exp, s, name)?;
        if s == OK {
            // The values are the oracle's (outputs: whatever the model computed).
            for (j, &vr) in vrs.iter().enumerate() {
                let v = &l.vars[vr as usize];
                if matches!(v.causality, Causality::Output) {
                    continue;
                }
                let want = l.o.values[vr as usize];
                match (ty, want) {
                    (GetTy::Real, _) if v.causality == Causality::Independent => {
                        prop_assert_eq!(r[j].to_bits(), l.o.time.to_bits())
                    }
                    (GetTy::Real, Scalar::Real(x)) => prop_assert_eq!(r[j].to_bits(), x.to_bits()),
                    (GetTy::Bool, Scalar::Bool(b)) => {
                        if l.v3 {
                            prop_assert_eq!(bytes[j], b as u8)
                        } else {
                            prop_assert_eq!(i32s[j], b as i32)
                        }
                    }
                    (GetTy::Int(IntTy::Integer2), Scalar::U64(u)) => {
                        prop_assert_eq!(i32s[j], i32::try_from(u).unwrap_or(i32::MAX))
                    }
                    (GetTy::Int(IntTy::Integer2 | IntTy::Int32), Scalar::Int(x)) => {
                        prop_assert_eq!(i32s[j] as i64, x)
                    }
                    (GetTy::Int(IntTy::Int64), Scalar::Int(x)) => prop_assert_eq!(i64s[j], x),
                    (GetTy::Int(IntTy::UInt64), Scalar::U64(u)) => prop_assert_eq!(u64s[j], u),
                    _ => prop_assert!(false, "unexpected value {want:?} for {ty:?}"),
                }
            }
        }
        self.check_live(k, s, name, !legal)?;
        Ok(())
    }

    /// [`Op::Deserialize`].
    fn deserialize(&mut self, i: u8, b: u8, m: Mutation, null_arg: bool) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        if self.blobs.is_empty() {
            return Ok(());
        }
        let blob = &self.blobs[b as usize % self.blobs.len()];
        let mut bytes = blob.bytes.clone();
        let intact = match m {
            Mutation::None => true,
            Mutation::Flip(p, x) => {
                let n = bytes.len();
                bytes[p as usize % n] ^= x;
                false
            }
            Mutation::Truncate(n) => {
                bytes.truncate(n as usize % bytes.len());
                false
            }
            Mutation::Extend => {
                bytes.push(b'}');
                false
            }
        };
        let l = &self.lives[k];
        let same = blob.v3 == l.v3 && blob.model == l.model;
        let snap = blob.snap.clone();
        let mut p = std::ptr::null_mut();
        let arg: *mut *mut c_void = if null_arg { std::ptr::null_mut() } else { &mut p };
        let s = deserialize(l, &bytes, arg);
        check(
            if intact && same && !null_arg { Exp::Ok } else { Exp::Err },
            s,
            "DeserializeFMUState",
        )?;
        if s == OK {
            let l = &mut self.lives[k];
            prop_assert!(!p.is_null() && l.states.iter().all(|s| s.0 != p));
            l.states.push((p, snap));
        } else {
            prop_assert!(p.is_null(), "a rejected blob gives no state");
        }
        self.check_live(k, s, "DeserializeFMUState", false)?;
        Ok(())
    }

    /// [`Op::DebugLogging`].
    fn debug_logging(&mut self, i: u8, on: bool, cats: Vec<u8>) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let names: Vec<CString> = cats
            .iter()
            .map(|&c| match CATEGORIES.get(c as usize % (CATEGORIES.len() + 1)) {
                Some((n, _)) => (*n).to_owned(),
                None => c"logNoSuchCategory".to_owned(),
            })
            .collect();
        let ptrs: Vec<*const c_char> = names.iter().map(|c| c.as_ptr()).collect();
        let l = &self.lives[k];
        count();
        let s = unsafe {
            if l.v3 {
                f3::fmi3SetDebugLogging(l.ptr, on, ptrs.len(), ptrs.as_ptr())
            } else {
                f2::fmi2SetDebugLogging(l.ptr, on as i32, ptrs.len(), ptrs.as_ptr())
            }
        };
        let unknown = names.iter().any(|n| n.as_c_str() == c"logNoSuchCategory");
        check(if unknown { Exp::Err } else { Exp::Ok }, s, "SetDebugLogging")?;
        self.check_live(k, s, "SetDebugLogging", false)?;
        if !unknown {
            let l = &mut self.lives[k];
            if names.is_empty() || names.iter().any(|n| n.as_c_str() == c"logAll") {
                l.log_on.iter_mut().for_each(|x| x.1 = on);
            }
            for n in &names {
                if let Some(x) = l.log_on.iter_mut().find(|x| x.0 == n.to_str().unwrap()) {
                    x.1 = on;
                }
            }
        }
        Ok(())
    }

    /// [`Op::Advance`].
    fn advance(&mut self, i: u8, h: u8) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let l = &self.lives[k];
        let i = k as u8;
        let inputs = |l: &Live| {
            let (vrs, vals): (Vec<_>, Vec<_>) = l
                .vars
                .iter()
                .filter(|v| v.causality == Causality::Input)
                .map(|v| v.vr)
                .zip(good_inputs(l.model, l.o.time))
                .map(|(vr, x)| (VrSel::Table(vr as u16), RealSel::Any(x)))
                .unzip();
            Op::SetReal {
                i,
                vrs,
                vals,
                n_delta: 0,
                null_vr: false,
                null_vals: false,
            }
        };
        let ops = match l.o.st {
            St::Instantiated if l.v3 => vec![Op::EnterInit(i, RealSel::Palette(0), false, RealSel::Palette(0))],
            St::Instantiated => vec![
                Op::Setup(i, RealSel::Palette(0), false, RealSel::Palette(0)),
                Op::EnterInit(i, RealSel::Palette(0), false, RealSel::Palette(0)),
            ],
            St::Init => vec![inputs(l), Op::ExitInit(i)],
            St::Step => vec![
                inputs(l),
                Op::DoStep {
                    i,
                    t_off: None,
                    h: h as usize % 5,
                    null_out: false,
                },
            ],
            St::Event => vec![Op::EnterStep(i)],
            St::Terminated | St::Error => vec![Op::Reset(i)],
        };
        for op in &ops {
            self.run(op)?;
        }
        Ok(())
    }

    /// [`Op::Setup`].
    fn setup(&mut self, i: u8, start: RealSel, stop_defined: bool, stop: RealSel) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let (start, stop) = (start.get(), stop.get());
        let l = &self.lives[k];
        if l.v3 {
            return Ok(());
        }
        let s = setup(l, start, stop_defined, stop);
        let legal = legal(F::SetupExperiment, l.o.st, false);
        let valid = start.is_finite() && (!stop_defined || !(stop.is_nan() || stop < start));
        check(
            if legal && valid { Exp::Ok } else { Exp::Err },
            s,
            "fmi2SetupExperiment",
        )?;
        if legal && valid {
            let o = &mut self.lives[k].o;
            o.start = start;
            o.time = start;
            o.stop = stop_defined.then_some(stop);
        }
        self.check_live(k, s, "fmi2SetupExperiment", !legal)?;
        Ok(())
    }

    /// [`Op::EnterInit`].
    fn enter_init(&mut self, i: u8, start: RealSel, stop_defined: bool, stop: RealSel) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let (start, stop) = (start.get(), stop.get());
        let l = &self.lives[k];
        let s = enter_init(l, start, stop_defined, stop);
        let legal = legal(F::EnterInit, l.o.st, l.v3);
        let (start, stop) = if l.v3 {
            (start, stop_defined.then_some(stop))
        } else {
            (l.o.start, l.o.stop)
        };
        let valid = start.is_finite() && stop.is_none_or(|s| !(s.is_nan() || s < start));
        check(
            if legal && valid { Exp::Ok } else { Exp::Err },
            s,
            "EnterInitializationMode",
        )?;
        if legal && valid {
            let o = &mut self.lives[k].o;
            o.st = St::Init;
            o.start = start;
            o.time = start;
            o.stop = stop;
        }
        self.check_live(k, s, "EnterInitializationMode", !legal)?;
        Ok(())
    }

    /// [`Op::ExitInit`].
    fn exit_init(&mut self, i: u8) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let l = &self.lives[k];
        let s = exit_init(l);
        let legal = legal(F::ExitInit, l.o.st, l.v3);
        let exp = if !legal {
            Exp::Err
        } else if l.o.dirty {
            Exp::OkOrErr
        } else if l.inputs_valid() {
            Exp::Ok
        } else {
            Exp::Err
        };
        check(exp, s, "ExitInitializationMode")?;
        let em = l.event_mode_used;
        self.error_state(k, s)?;
        if legal && succeeded(s) {
            let o = &mut self.lives[k].o;
            o.st = if em { St::Event } else { St::Step };
            o.samples = 1;
            o.time = o.start;
        }
        self.check_live(k, s, "ExitInitializationMode", !legal)?;
        Ok(())
    }

    /// [`Op::DoStep`].
    fn do_step(&mut self, i: u8, t_off: Option<RealSel>, h: usize, null_out: bool) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let l = &self.lives[k];
        let h = STEPS[h % STEPS.len()];
        let t = match t_off {
            None => l.o.time,
            Some(x) => l.o.time + x.get(),
        };
        let s = do_step(l, t, h, null_out && l.v3);
        let legal = legal(F::DoStep, l.o.st, l.v3);
        let (exp, next) = self.expect_step(k, t, h, null_out && l.v3);
        let exp = if legal { exp } else { Exp::Err };
        check(exp, s, "DoStep")?;
        if legal && (succeeded(s) || self.error_state(k, s)?) {
            let o = &mut self.lives[k].o;
            o.time += h;
            o.samples = next.expect("a successful step has a sample count");
        }
        self.check_live(k, s, "DoStep", !legal)?;
        Ok(())
    }

    /// [`Op::GetState`].
    fn get_state(&mut self, i: u8, overwrite: Option<StateSel>) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let (mut p, exp) = match overwrite {
            None => (std::ptr::null_mut(), Exp::Ok),
            Some(sel) => {
                let p = self.state_ptr(k, sel);
                let own = self.lives[k].states.iter().any(|s| s.0 == p);
                (p, if p.is_null() || own { Exp::Ok } else { Exp::Err })
            }
        };
        let before = p;
        let l = &self.lives[k];
        let s = get_state(l, &mut p);
        check(exp, s, "GetFMUState")?;
        if s == OK {
            let snap = l.o.clone();
            let l = &mut self.lives[k];
            if before.is_null() {
                prop_assert!(!p.is_null());
                prop_assert!(l.states.iter().all(|s| s.0 != p), "a new state has a new address");
                l.states.push((p, snap));
            } else {
                prop_assert_eq!(p, before, "an overwritten state keeps its address");
                l.states.iter_mut().find(|s| s.0 == p).unwrap().1 = snap;
            }
        }
        self.check_live(k, s, "GetFMUState", false)?;
        Ok(())
    }

    /// [`Op::SetState`].
    fn set_state(&mut self, i: u8, sel: StateSel) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let p = self.state_ptr(k, sel);
        let l = &self.lives[k];
        let s = set_state(l, p);
        let found = l.states.iter().find(|s| s.0 == p).map(|s| s.1.clone());
        check(
            if found.is_some() && !p.is_null() {
                Exp::Ok
            } else {
                Exp::Err
            },
            s,
            "SetFMUState",
        )?;
        if let Some(snap) = found.filter(|_| s == OK) {
            self.lives[k].o = snap;
        }
        self.check_live(k, s, "SetFMUState", false)?;
        Ok(())
    }

    /// [`Op::FreeState`].
    fn free_state(&mut self, i: u8, sel: StateSel, null_arg: bool) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let mut p = self.state_ptr(k, sel);
        let l = &self.lives[k];
        let found = l.states.iter().position(|s| s.0 == p);
        let was_null = p.is_null();
        let arg: *mut *mut c_void = if null_arg { std::ptr::null_mut() } else { &mut p };
        let s = free_state(l, arg);
        let exp = if null_arg {
            Exp::Err
        } else if was_null || found.is_some() {
            Exp::Ok
        } else {
            Exp::Err
        };
        check(exp, s, "FreeFMUState")?;
        if s == OK && !null_arg {
            prop_assert!(p.is_null(), "FreeFMUState sets the pointer to NULL");
            if let Some(j) = found {
                let (q, _) = self.lives[k].states.swap_remove(j);
                self.freed.push(q);
            }
        }
        self.check_live(k, s, "FreeFMUState", false)?;
        Ok(())
    }

    /// [`Op::Serialize`].
    fn serialize(&mut self, i: u8, sidx: u8, short: bool) -> Result<(), TestCaseError> {
        let Some(k) = self.pick(i) else { return Ok(()) };
        let l = &self.lives[k];
        if l.states.is_empty() {
            return Ok(());
        }
        let (p, snap) = l.states[sidx as usize % l.states.len()].clone();
        let (s, bytes) = serialize(l, p, short);
        check(if short { Exp::Err } else { Exp::Ok }, s, "Serialize")?;
        if s == OK {
            self.blobs.push(Blob {
                bytes,
                v3: l.v3,
                model: l.model,
                snap,
            });
        }
        self.check_live(k, s, "Serialize", false)?;
        Ok(())
    }
}
