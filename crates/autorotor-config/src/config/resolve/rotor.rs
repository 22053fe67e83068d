//! `[rotor]`: geometry, mass properties and flap stops.

use autorotor_core::model::presets;
use autorotor_core::model::rotor::{HubKind, Rotation, Rotor};
use autorotor_core::model::units::rpm_to_rad_s;

use crate::config::resolved::{
    InitialCfg, NumericsCfg, RotorCfg, StopsCfg, TeeterCfg, TeeterStopsCfg,
};
use crate::config::schema;
use crate::error::ConfigError;

use super::{with_unit, Res, Resolver, DEFAULT_TIP_LOSS};

impl Resolver<'_> {
    fn preset_hint() -> String {
        format!(
            "or start from a preset: `preset = \"prototype-30ft\"` (one of {})",
            presets::names().join(", ")
        )
    }

    fn missing_rotor_key(&self, path: &str) -> ConfigError {
        self.missing(path, "required when no preset is given")
            .add_help(Self::preset_hint())
    }

    /// Without a preset every geometry and mass key is required: report all
    /// that are missing at once.
    fn all_rotor_keys_given(&self) -> Res<()> {
        let r = &self.raw.rotor;
        let required = [
            ("blades", r.blades.is_some()),
            ("radius_m", r.radius_m.is_some()),
            ("chord_m", r.chord_m.is_some()),
            ("root_cutout_m", r.root_cutout_m.is_some()),
            // A teetering hub has no hinge offset: 0 unless given.
            (
                "hinge_offset_m",
                r.hinge_offset_m.is_some() || self.teetering(),
            ),
            ("flap_inertia_kg_m2", r.flap_inertia_kg_m2.is_some()),
            ("blade_weight_moment_nm", r.blade_weight_moment_nm.is_some()),
            ("polar_inertia_kg_m2", r.polar_inertia_kg_m2.is_some()),
        ];
        let missing: Vec<String> = required
            .iter()
            .filter(|(_, given)| !given)
            .map(|(k, _)| format!("rotor.{k}"))
            .collect();
        let Some((first, rest)) = missing.split_first() else {
            return Ok(());
        };
        let why = if rest.is_empty() {
            "required when no preset is given".to_string()
        } else {
            format!(
                "required when no preset is given, and so are {}",
                rest.join(", ")
            )
        };
        Err(self.missing(first, &why).add_help(Self::preset_hint()))
    }

    /// The file's value, else the preset's, else an error.
    fn rotor_num(&self, key: &str, raw: Option<f64>, preset: Option<f64>) -> Res<f64> {
        raw.or(preset)
            .ok_or_else(|| self.missing_rotor_key(&format!("rotor.{key}")))
    }

    pub(super) fn rotor(&self) -> Res<RotorCfg> {
        let r = &self.raw.rotor;
        let p = self.preset_rotor.as_ref();
        if p.is_none() {
            self.all_rotor_keys_given()?;
        }
        let blades_raw = match r.blades {
            Some(b) => b,
            None => match p {
                Some(p) => p.blades as i64,
                None => return Err(self.missing_rotor_key("rotor.blades")),
            },
        };
        let blades = self.integer("rotor.blades", blades_raw, 1, 20)?;
        let teetering = self.teetering();
        if teetering && blades != 2 {
            return Err(self.invalid(
                "rotor.blades",
                &["rotor.hub"],
                format!(
                    "{blades}{} blades with rotor.hub = \"teetering\": a teetering hub has exactly 2 blades",
                    self.origin("rotor.blades")
                ),
                "must be 2 with a teetering hub".into(),
            )
            .add_help("set rotor.blades = 2, or rotor.hub = \"articulated\""));
        }

        let radius_m = self.rotor_num("radius_m", r.radius_m, p.map(|p| p.radius_m))?;
        self.check(
            "rotor.radius_m",
            radius_m,
            radius_m > 0.0 && radius_m < 100.0,
            "> 0 and < 100 m",
        )?;
        let radius = with_unit(radius_m, "m");

        let hinge_offset_m = if teetering {
            r.hinge_offset_m.unwrap_or(0.0)
        } else {
            self.rotor_num(
                "hinge_offset_m",
                r.hinge_offset_m,
                p.map(|p| p.hinge_offset_m),
            )?
        };
        if teetering && hinge_offset_m != 0.0 {
            return Err(self.invalid(
                "rotor.hinge_offset_m",
                &["rotor.hub"],
                format!(
                    "{} with rotor.hub = \"teetering\": a teetering hub has no flapping hinge offset",
                    with_unit(hinge_offset_m, "m")
                ),
                "must be 0 m with a teetering hub".into(),
            ));
        }
        self.check_rel(
            "rotor.hinge_offset_m",
            &["rotor.radius_m"],
            hinge_offset_m,
            hinge_offset_m >= 0.0 && hinge_offset_m < radius_m,
            &format!("≥ 0 and < rotor.radius_m = {radius}"),
        )?;

        let tip_loss = r
            .tip_loss
            .or(p.map(|p| p.tip_loss))
            .unwrap_or(DEFAULT_TIP_LOSS);
        self.check(
            "rotor.tip_loss",
            tip_loss,
            tip_loss > 0.0 && tip_loss <= 1.0,
            "> 0 and ≤ 1",
        )?;

        let root_cutout_m =
            self.rotor_num("root_cutout_m", r.root_cutout_m, p.map(|p| p.root_cutout_m))?;
        let tip_station_m = tip_loss * radius_m;
        self.check_rel(
            "rotor.root_cutout_m",
            &["rotor.hinge_offset_m", "rotor.tip_loss", "rotor.radius_m"],
            root_cutout_m,
            root_cutout_m >= hinge_offset_m && root_cutout_m < tip_station_m,
            &format!(
                "≥ rotor.hinge_offset_m = {} and < rotor.tip_loss · rotor.radius_m = {}",
                with_unit(hinge_offset_m, "m"),
                with_unit(tip_station_m, "m")
            ),
        )?;

        let chord_m = self.rotor_num("chord_m", r.chord_m, p.map(|p| p.chord_m))?;
        self.check_rel(
            "rotor.chord_m",
            &["rotor.radius_m"],
            chord_m,
            chord_m > 0.0 && chord_m < radius_m,
            &format!("> 0 and < rotor.radius_m = {radius}"),
        )?;

        let twist_deg = r.twist_deg.or(p.map(|p| p.twist_deg)).unwrap_or(0.0);
        self.check(
            "rotor.twist_deg",
            twist_deg,
            twist_deg > -90.0 && twist_deg < 90.0,
            "> −90° and < 90°",
        )?;

        let flap_inertia_kg_m2 = self.rotor_num(
            "flap_inertia_kg_m2",
            r.flap_inertia_kg_m2,
            p.map(|p| p.flap_inertia_kg_m2),
        )?;
        self.check(
            "rotor.flap_inertia_kg_m2",
            flap_inertia_kg_m2,
            flap_inertia_kg_m2 > 0.0,
            "> 0 kg·m²",
        )?;

        let blade_weight_moment_nm = self.rotor_num(
            "blade_weight_moment_nm",
            r.blade_weight_moment_nm,
            p.map(|p| p.blade_weight_moment_nm),
        )?;
        self.check(
            "rotor.blade_weight_moment_nm",
            blade_weight_moment_nm,
            blade_weight_moment_nm >= 0.0,
            "≥ 0 N·m",
        )?;

        // Blade mass: the file's, else the preset's while the quantities it
        // derives from are the preset's, else the uniform blade.
        let derived_overridden =
            r.flap_inertia_kg_m2.is_some() || r.radius_m.is_some() || r.hinge_offset_m.is_some();
        let blade_mass_kg = match (r.blade_mass_kg, p) {
            (Some(m), _) => m,
            (None, Some(p)) if !derived_overridden => p.blade_mass_kg,
            _ => Rotor::uniform_blade_mass_kg(flap_inertia_kg_m2, radius_m - hinge_offset_m),
        };
        self.check_rel(
            "rotor.blade_mass_kg",
            &[
                "rotor.flap_inertia_kg_m2",
                "rotor.radius_m",
                "rotor.hinge_offset_m",
            ],
            blade_mass_kg,
            blade_mass_kg >= 0.0,
            "≥ 0 kg",
        )?;

        let polar_inertia_kg_m2 = self.rotor_num(
            "polar_inertia_kg_m2",
            r.polar_inertia_kg_m2,
            p.map(|p| p.polar_inertia_kg_m2),
        )?;
        let rotation = r
            .rotation
            .or(p.map(|p| p.rotation))
            .unwrap_or(Rotation::CounterClockwise);
        let pivot_distance_m = r
            .pivot_distance_m
            .or(p.map(|p| p.pivot_distance_m))
            .unwrap_or(0.0);
        let cfg = RotorCfg {
            blades,
            radius_m,
            chord_m,
            root_cutout_m,
            hinge_offset_m,
            twist_deg,
            tip_loss,
            flap_inertia_kg_m2,
            blade_weight_moment_nm,
            blade_mass_kg,
            polar_inertia_kg_m2,
            pivot_distance_m,
            rotation,
            stops: None,
            teeter: None,
        };
        let blades_j0 = blades as f64 * blades_polar_inertia(&cfg);
        self.check_rel(
            "rotor.polar_inertia_kg_m2",
            &[
                "rotor.flap_inertia_kg_m2",
                "rotor.blade_mass_kg",
                "rotor.blade_weight_moment_nm",
                "rotor.hinge_offset_m",
                "rotor.blades",
            ],
            polar_inertia_kg_m2,
            polar_inertia_kg_m2 >= blades_j0,
            &format!(
                "at least the blades' own polar inertia b·J(0) = {} (hub inertia ≥ 0)",
                with_unit(blades_j0, "kg·m²")
            ),
        )?;
        self.check_rel(
            "rotor.pivot_distance_m",
            &["rotor.radius_m"],
            pivot_distance_m,
            pivot_distance_m.abs() < 10.0 * radius_m,
            &format!(
                "finite with |l| < 10 · rotor.radius_m = {}",
                with_unit(10.0 * radius_m, "m")
            ),
        )?;
        Ok(cfg)
    }

    pub(super) fn stops(
        &self,
        rotor: &RotorCfg,
        initial: &InitialCfg,
        numerics: &NumericsCfg,
    ) -> Res<Option<StopsCfg>> {
        let r = &self.raw.rotor;
        let preset_stops = self.preset_rotor.as_ref().and_then(|p| p.stops.clone());
        let given = [
            ("rotor.flap_stop_up_deg", r.flap_stop_up_deg.is_some()),
            ("rotor.flap_stop_down_deg", r.flap_stop_down_deg.is_some()),
            (
                "rotor.flap_stop_stiffness_nm_rad",
                r.flap_stop_stiffness_nm_rad.is_some(),
            ),
            (
                "rotor.flap_stop_damping_nm_s_rad",
                r.flap_stop_damping_nm_s_rad.is_some(),
            ),
        ];
        let first_given = given.iter().find(|(_, g)| *g).map(|(p, _)| *p);
        if self.teetering() {
            let on = r.flap_stops == Some(true);
            if let Some(path) = first_given.or(on.then_some("rotor.flap_stops")) {
                return Err(self
                    .invalid(
                        path,
                        &["rotor.hub"],
                        "is set but rotor.hub = \"teetering\": a teetering hub has no flap stops"
                            .into(),
                        "not used by a teetering hub".into(),
                    )
                    .add_help("its blades stop on the teeter stops: use rotor.teeter_stop_deg"));
            }
            return Ok(None);
        }
        let enabled = r
            .flap_stops
            .unwrap_or(preset_stops.is_some() || first_given.is_some());
        if !enabled {
            if let Some(path) = first_given {
                return Err(self.invalid(
                    path,
                    &[],
                    "is set but rotor.flap_stops = false".into(),
                    "not used while the stops are off".into(),
                ));
            }
            return Ok(None);
        }
        let ps = preset_stops.as_ref();
        let why = "required when the flap stops are on (rotor.flap_stops, or the other stop angle)";
        let up_deg = r
            .flap_stop_up_deg
            .or(ps.map(|s| s.up_deg))
            .ok_or_else(|| self.missing("rotor.flap_stop_up_deg", why))?;
        let down_deg = r
            .flap_stop_down_deg
            .or(ps.map(|s| s.down_deg))
            .ok_or_else(|| self.missing("rotor.flap_stop_down_deg", why))?;
        self.check(
            "rotor.flap_stop_up_deg",
            up_deg,
            up_deg > 0.0 && up_deg <= 90.0,
            "> 0° and ≤ 90°",
        )?;
        self.check(
            "rotor.flap_stop_down_deg",
            down_deg,
            (-90.0..0.0).contains(&down_deg),
            "≥ −90° and < 0°",
        )?;
        let (stiffness_nm_rad, damping_nm_s_rad) = self.stop_contact(
            (
                "rotor.flap_stop_stiffness_nm_rad",
                "rotor.flap_stop_damping_nm_s_rad",
            ),
            (r.flap_stop_stiffness_nm_rad, r.flap_stop_damping_nm_s_rad),
            ps.map(|s| (s.stiffness_nm_rad, s.damping_nm_s_rad)),
            rotor.flap_inertia_kg_m2,
            initial,
            numerics,
        )?;
        Ok(Some(StopsCfg {
            up_deg,
            down_deg,
            stiffness_nm_rad,
            damping_nm_s_rad,
        }))
    }
}

/// The keys of a teetering hub (`rotor.hub = "teetering"`).
const TEETER_KEYS: &[&str] = &[
    "rotor.undersling_m",
    "rotor.precone_deg",
    "rotor.delta3_deg",
    "rotor.teeter_stop_deg",
    "rotor.teeter_stop_stiffness_nm_rad",
    "rotor.teeter_stop_damping_nm_s_rad",
    "rotor.teeter_spring_nm_rad",
    "rotor.teeter_damper_nm_s_rad",
];

impl Resolver<'_> {
    /// Whether the rotor has a teetering hub (`rotor.hub`, else the preset's).
    /// A stop's contact stiffness and damping (N·m/rad, N·m·s/rad): given,
    /// the preset's, or by default a contact frequency 8× the reference
    /// rotor speed (max(|Ω0|, Ω_min)) with damping ratio 0.5 on the inertia
    /// `inertia_kg_m2` that hits the stop (docs/theory.md §3.4).
    fn stop_contact(
        &self,
        keys: (&str, &str),
        given: (Option<f64>, Option<f64>),
        preset: Option<(f64, f64)>,
        inertia_kg_m2: f64,
        initial: &InitialCfg,
        numerics: &NumericsCfg,
    ) -> Res<(f64, f64)> {
        let omega_ref = initial
            .rotor_speed
            .rad_s()
            .abs()
            .max(rpm_to_rad_s(numerics.min_rotor_speed_rpm));
        let stiffness_nm_rad = given
            .0
            .or(preset.map(|p| p.0))
            .unwrap_or(inertia_kg_m2 * (8.0 * omega_ref).powi(2));
        self.check(
            keys.0,
            stiffness_nm_rad,
            stiffness_nm_rad > 0.0,
            "> 0 N·m/rad",
        )?;
        let damping_nm_s_rad = given
            .1
            .or(preset.map(|p| p.1))
            .unwrap_or(2.0 * 0.5 * inertia_kg_m2 * 8.0 * omega_ref);
        self.check(
            keys.1,
            damping_nm_s_rad,
            damping_nm_s_rad >= 0.0,
            "≥ 0 N·m·s/rad",
        )?;
        Ok((stiffness_nm_rad, damping_nm_s_rad))
    }

    fn teetering(&self) -> bool {
        let preset = self.preset_rotor.as_ref().map(|p| p.teeter.is_some());
        match self.raw.rotor.hub {
            Some(h) => h == HubKind::Teetering,
            None => preset.unwrap_or(false),
        }
    }

    /// The teetering hub: its keys checked, the stop contact's defaults
    /// scaled like the flap stops' (contact frequency 8× the reference rotor
    /// speed, damping ratio 0.5) on the pair's teeter inertia 2·I_h.
    pub(super) fn teeter(
        &self,
        rotor: &RotorCfg,
        initial: &InitialCfg,
        numerics: &NumericsCfg,
    ) -> Res<Option<TeeterCfg>> {
        let r = &self.raw.rotor;
        if !self.teetering() {
            if let Some(path) = TEETER_KEYS.iter().find(|p| schema::given(self.raw, p)) {
                return Err(self
                    .invalid(
                        path,
                        &["rotor.hub"],
                        "is set but the hub is articulated: it needs rotor.hub = \"teetering\""
                            .into(),
                        "only used by a teetering hub".into(),
                    )
                    .add_help("add `hub = \"teetering\"` to [rotor] (2 blades, no hinge offset)"));
            }
            return Ok(None);
        }
        let pt = self.preset_rotor.as_ref().and_then(|p| p.teeter.clone());
        let pt = pt.as_ref();
        let radius = with_unit(rotor.radius_m, "m");
        let undersling_m = r.undersling_m.or(pt.map(|t| t.undersling_m)).unwrap_or(0.0);
        self.check_rel(
            "rotor.undersling_m",
            &["rotor.radius_m"],
            undersling_m,
            undersling_m.abs() < rotor.radius_m,
            &format!("|u| < rotor.radius_m = {radius}"),
        )?;
        let precone_deg = r.precone_deg.or(pt.map(|t| t.precone_deg)).unwrap_or(0.0);
        self.check(
            "rotor.precone_deg",
            precone_deg,
            (-60.0..=60.0).contains(&precone_deg),
            "≥ −60° and ≤ 60°",
        )?;
        let delta3_deg = r.delta3_deg.or(pt.map(|t| t.delta3_deg)).unwrap_or(0.0);
        self.check(
            "rotor.delta3_deg",
            delta3_deg,
            (-60.0..=60.0).contains(&delta3_deg),
            "≥ −60° and ≤ 60°",
        )?;
        let spring_nm_rad = r
            .teeter_spring_nm_rad
            .or(pt.map(|t| t.spring_nm_rad))
            .unwrap_or(0.0);
        self.check(
            "rotor.teeter_spring_nm_rad",
            spring_nm_rad,
            spring_nm_rad >= 0.0,
            "≥ 0 N·m/rad",
        )?;
        let damper_nm_s_rad = r
            .teeter_damper_nm_s_rad
            .or(pt.map(|t| t.damper_nm_s_rad))
            .unwrap_or(0.0);
        self.check(
            "rotor.teeter_damper_nm_s_rad",
            damper_nm_s_rad,
            damper_nm_s_rad >= 0.0,
            "≥ 0 N·m·s/rad",
        )?;
        let ps = pt.and_then(|t| t.stops.as_ref());
        let stop_deg = r.teeter_stop_deg.or(ps.map(|s| s.stop_deg));
        let stops = match stop_deg {
            None => {
                let contact = [
                    (
                        "rotor.teeter_stop_stiffness_nm_rad",
                        r.teeter_stop_stiffness_nm_rad,
                    ),
                    (
                        "rotor.teeter_stop_damping_nm_s_rad",
                        r.teeter_stop_damping_nm_s_rad,
                    ),
                ];
                if let Some((path, _)) = contact.iter().find(|(_, v)| v.is_some()) {
                    return Err(self.invalid(
                        path,
                        &[],
                        "is set but rotor.teeter_stop_deg is not: there are no teeter stops".into(),
                        "not used without teeter stops".into(),
                    ));
                }
                None
            }
            Some(stop_deg) => {
                self.check(
                    "rotor.teeter_stop_deg",
                    stop_deg,
                    (0.5..=90.0).contains(&stop_deg),
                    "≥ 0.5° and ≤ 90° (the stops are at ±teeter_stop_deg)",
                )?;
                // The pair turns about the teeter axis: 2·I_h.
                let (stiffness_nm_rad, damping_nm_s_rad) = self.stop_contact(
                    (
                        "rotor.teeter_stop_stiffness_nm_rad",
                        "rotor.teeter_stop_damping_nm_s_rad",
                    ),
                    (
                        r.teeter_stop_stiffness_nm_rad,
                        r.teeter_stop_damping_nm_s_rad,
                    ),
                    ps.map(|s| (s.stiffness_nm_rad, s.damping_nm_s_rad)),
                    2.0 * rotor.flap_inertia_kg_m2,
                    initial,
                    numerics,
                )?;
                Some(TeeterStopsCfg {
                    stop_deg,
                    stiffness_nm_rad,
                    damping_nm_s_rad,
                })
            }
        };
        let cfg = TeeterCfg {
            undersling_m,
            precone_deg,
            delta3_deg,
            stops,
            spring_nm_rad,
            damper_nm_s_rad,
        };
        // The core's own check, as a last guard (every case above is checked
        // first with its key, unit and range).
        let mut full = rotor.clone();
        full.teeter = Some(cfg.clone());
        if let Err(why) = full.to_core().validate() {
            return Err(self.invalid("rotor.hub", &[], why, "not a valid teetering hub".into()));
        }
        Ok(Some(cfg))
    }
}

/// One blade's polar inertia about the shaft at β = 0, J(0), kg·m².
fn blades_polar_inertia(r: &RotorCfg) -> f64 {
    r.to_core().blade_polar_inertia_kg_m2(0.0)
}
