//! Overrides: values set by key on top of a configuration file (a sweep's
//! grid point, the Python package's `overrides=`, the paper reproduction's
//! edits), applied to the typed raw configuration ([`RawConfig`]) before it
//! is resolved ([`crate::config::Parsed::load_with`]). Resolution then sees
//! each key as given, exactly as if the file had it, so a derived default
//! follows the keys given (the preset's blade mass only while I_h, R and e
//! are the preset's; a stop's stiffness from the initial rotor speed). No
//! TOML text is written or parsed again.
//!
//! The key registry ([`schema::KEYS`]) names each key's field of the raw
//! configuration ([`Field`]); a value reaches its field through serde, as the
//! file's values do, so a value of the wrong type is refused with the
//! message a file would get. A value replaces whatever the key held (a number
//! makes a schedule table a constant); a key of a schedule's table
//! (`maneuver.shaft_angle_deg.dip.depth`) is set inside it, the table added
//! when missing.

use autorotor_core::aero::Kinematics;
use autorotor_core::airfoil::Surface;
use autorotor_core::inflow::InflowKind;
use autorotor_core::model::rotor::{HubKind, Rotation};
use autorotor_core::rotor_system::{FlapEquation, RotorSpeedEquation};
use autorotor_core::schedule::Interpolation;
use autorotor_core::simulate::SettleKind;
use serde::de::DeserializeOwned;

use crate::config::raw::{
    by_name, AirfoilKind, PerBlade, RawAirfoilFile, RawConfig, RawDip, RawSchedule, RawShape,
};
use crate::config::schema::{self, Field, ValueKind, KEYS};
use crate::format::{toml_float, toml_string};

/// One override: a dotted key (`maneuver.shaft_angle_deg`) and its value.
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    pub key: String,
    pub value: toml::Value,
}

impl Override {
    /// `key` set to `value`.
    pub fn new(key: impl Into<String>, value: toml::Value) -> Override {
        Override {
            key: key.into(),
            value,
        }
    }

    /// A grid number for `key`: an integer for an integer key when it is
    /// whole (else the float, which the key's type then refuses).
    pub fn number(key: &str, v: f64) -> Override {
        let integer = schema::value_kind(key) == Some(ValueKind::Integer);
        let value = if integer && v.fract() == 0.0 && v.abs() < 9.007e15 {
            toml::Value::Integer(v as i64)
        } else {
            toml::Value::Float(v)
        };
        Override::new(key, value)
    }

    /// `key` set to a value written in TOML (`6.5`, `"shipped"`,
    /// `{ t_s = [0, 1], values = [4, 6] }`).
    pub fn parse(key: &str, toml_text: &str) -> Result<Override, String> {
        use serde::Deserialize;
        toml::Value::deserialize(toml::de::ValueDeserializer::new(toml_text))
            .map(|value| Override::new(key, value))
            .map_err(|e| format!("`{toml_text}` is not a TOML value: {}", e.message()))
    }

    /// The value as TOML text, as messages show it (a float in its shortest
    /// form that reads back to it).
    pub fn value_text(&self) -> String {
        toml_text(&self.value)
    }
}

fn toml_text(v: &toml::Value) -> String {
    match v {
        toml::Value::Float(x) => toml_float(*x),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Boolean(b) => b.to_string(),
        toml::Value::String(s) => toml_string(s),
        toml::Value::Datetime(d) => d.to_string(),
        toml::Value::Array(items) => {
            let items: Vec<String> = items.iter().map(toml_text).collect();
            format!("[{}]", items.join(", "))
        }
        toml::Value::Table(t) => {
            let items: Vec<String> = t
                .iter()
                .map(|(k, v)| format!("{k} = {}", toml_text(v)))
                .collect();
            format!("{{ {} }}", items.join(", "))
        }
    }
}

/// Why an override cannot be applied.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Refusal {
    /// The key cannot be set: unknown, or inside a value that is not a table.
    Key(String),
    /// The value does not have the key's type (serde's message, as a file's
    /// value would get it).
    Type(String),
}

/// Set `o.key` to `o.value` in `raw`.
pub fn apply(raw: &mut RawConfig, o: &Override) -> Result<(), Refusal> {
    let key = o.key.as_str();
    if let Some(refusal) = positional_table(key, &o.value) {
        return Err(refusal);
    }
    if let Some(info) = KEYS.iter().find(|i| i.path == key) {
        return match info.field {
            Field::Value { set, .. } => set(raw, &o.value).map_err(Refusal::Type),
            Field::Schedule(slot) => store(slot(raw), &o.value).map_err(Refusal::Type),
            Field::InSchedule { .. } | Field::InArray => Err(Refusal::Key(format!(
                "cannot set `{key}` alone: it is a field of each table of `{}`; set that key",
                key.rsplit_once('.').map_or(key, |(parent, _)| parent)
            ))),
        };
    }
    if let Some((schedule, sub)) = schema::schedule_key(key) {
        let Some(Field::InSchedule { set, .. }) = schema::schedule_field(sub) else {
            return Err(Refusal::Key(unknown(key)));
        };
        let Some(Field::Schedule(slot)) = KEYS.iter().find(|i| i.path == schedule).map(|i| i.field)
        else {
            return Err(Refusal::Key(unknown(key)));
        };
        let slot = slot(raw);
        if let Some(RawSchedule::Constant(_)) = slot {
            return Err(Refusal::Key(format!(
                "cannot set `{key}`: `{schedule}` is a number in the configuration, not a table"
            )));
        }
        let RawSchedule::Shaped(shape) =
            slot.get_or_insert_with(|| RawSchedule::Shaped(RawShape::default()))
        else {
            unreachable!("a constant schedule was refused above");
        };
        return set(shape, &o.value).map_err(Refusal::Type);
    }
    if let Some(info) = KEYS
        .iter()
        .find(|i| key.starts_with(&format!("{}.", i.path)))
    {
        let takes = match info.field.kind() {
            ValueKind::Number => "a number",
            ValueKind::Integer => "an integer",
            ValueKind::Other => "a value",
        };
        return Err(Refusal::Key(format!(
            "cannot set `{key}`: `{}` takes {takes}, not a table",
            info.path
        )));
    }
    Err(Refusal::Key(unknown(key)))
}

/// "unknown key (did you mean `rotor.radius_m`?); the keys in [rotor] are: …".
fn unknown(key: &str) -> String {
    let mut msg = "unknown key".to_string();
    if let Some(c) = schema::closest(key, KEYS.iter().map(|k| k.path)) {
        msg.push_str(&format!(" (did you mean `{c}`?)"));
    }
    if let Some((table, _)) = key.rsplit_once('.') {
        let keys: Vec<&str> = KEYS
            .iter()
            .filter_map(|k| k.path.strip_prefix(table)?.strip_prefix('.'))
            .filter(|rest| !rest.contains('.'))
            .collect();
        if !keys.is_empty() {
            msg.push_str(&format!("; the keys in [{table}] are: {}", keys.join(", ")));
        }
    }
    msg
}

/// An array where a table is expected (serde would read it as the table's
/// fields by position), refused as in a file.
fn positional_table(path: &str, v: &toml::Value) -> Option<Refusal> {
    match v {
        toml::Value::Array(items) => {
            if let Some(table) = schema::expected_table(path) {
                return Some(Refusal::Type(format!(
                    "wrong type: expected {table}, found an array (give the fields by name)"
                )));
            }
            items
                .iter()
                .enumerate()
                .find_map(|(i, item)| positional_table(&format!("{path}[{i}]"), item))
        }
        toml::Value::Table(t) => t
            .iter()
            .find_map(|(k, item)| positional_table(&format!("{path}.{k}"), item)),
        _ => None,
    }
}

/// The type of a raw configuration field, as an override sets it.
pub trait Settable: Sized {
    /// What the key takes (for `sweep`, which sets numbers).
    const KIND: ValueKind;
    /// The value read as this type, or serde's message.
    fn from_value(v: &toml::Value) -> Result<Self, String>;
}

/// Store `v` read as `T` in `slot` (replacing what it held).
pub fn store<T: Settable>(slot: &mut Option<T>, v: &toml::Value) -> Result<(), String> {
    *slot = Some(T::from_value(v)?);
    Ok(())
}

/// The [`ValueKind`] of the field `field` returns (the argument only names
/// the field's type).
pub const fn kind_of<C, T: Settable>(_field: fn(&mut C) -> &mut Option<T>) -> ValueKind {
    T::KIND
}

/// A value read by serde, as the file's values are.
fn by_serde<T: DeserializeOwned>(v: &toml::Value) -> Result<T, String> {
    T::deserialize(v.clone()).map_err(|e| e.message().to_string())
}

macro_rules! settable_by_serde {
    ($($kind:ident: $($t:ty),+;)+) => {
        $($(
            impl Settable for $t {
                const KIND: ValueKind = ValueKind::$kind;
                fn from_value(v: &toml::Value) -> Result<Self, String> {
                    by_serde(v)
                }
            }
        )+)+
    };
}

settable_by_serde! {
    Number: f64, PerBlade, RawSchedule;
    Integer: i64;
    Other: bool, String, Vec<f64>, RawDip, Vec<RawAirfoilFile>, AirfoilKind;
}

/// serde's word for what a value is (`integer `5``), for a choice given as
/// something other than a name.
fn unexpected(v: &toml::Value) -> String {
    match v {
        toml::Value::Integer(i) => format!("integer `{i}`"),
        toml::Value::Float(x) => format!("floating point `{x}`"),
        toml::Value::Boolean(b) => format!("boolean `{b}`"),
        toml::Value::Array(_) => "sequence".into(),
        toml::Value::Table(_) => "map".into(),
        toml::Value::String(s) => format!("string {s:?}"),
        toml::Value::Datetime(d) => format!("datetime `{d}`"),
    }
}

macro_rules! settable_by_name {
    ($($t:ty),+) => {
        $(
            impl Settable for $t {
                const KIND: ValueKind = ValueKind::Other;
                fn from_value(v: &toml::Value) -> Result<Self, String> {
                    if !v.is_str() {
                        let names: Vec<String> = <$t as autorotor_core::Named>::NAMES
                            .iter()
                            .map(|n| format!("\"{n}\""))
                            .collect();
                        return Err(format!(
                            "invalid type: {}, expected one of {}",
                            unexpected(v),
                            names.join(", ")
                        ));
                    }
                    by_name::<_, $t>(v.clone())
                        .map_err(|e| e.message().to_string())?
                        .ok_or_else(|| "no value".to_string())
                }
            }
        )+
    };
}

settable_by_name!(
    Rotation,
    HubKind,
    Surface,
    FlapEquation,
    RotorSpeedEquation,
    InflowKind,
    Kinematics,
    Interpolation,
    SettleKind
);

#[cfg(test)]
mod tests {
    use super::*;

    fn set(raw: &mut RawConfig, key: &str, toml_text: &str) -> Result<(), Refusal> {
        apply(raw, &Override::parse(key, toml_text).unwrap())
    }

    #[test]
    fn values_replace_add_and_reach_into_schedule_tables() {
        let mut raw: RawConfig = toml::from_str(
            "preset = \"x\"\n[maneuver]\nshaft_angle_deg = 4.0\n\
             airspeed_m_s = { dip = { base = 30.0, depth = 5.0 } }\n",
        )
        .unwrap();
        set(&mut raw, "maneuver.shaft_angle_deg", "6.5").unwrap();
        assert_eq!(
            raw.maneuver.shaft_angle_deg,
            Some(RawSchedule::Constant(6.5))
        );
        set(&mut raw, "maneuver.airspeed_m_s.dip.depth", "2.0").unwrap();
        let Some(RawSchedule::Shaped(shape)) = &raw.maneuver.airspeed_m_s else {
            panic!("{:?}", raw.maneuver.airspeed_m_s)
        };
        let dip = shape.dip.as_ref().unwrap();
        assert_eq!((dip.base, dip.depth), (Some(30.0), Some(2.0)));
        set(&mut raw, "maneuver.collective_deg.dip.base", "5").unwrap();
        assert!(matches!(
            raw.maneuver.collective_deg,
            Some(RawSchedule::Shaped(_))
        ));
        assert!(!schema::given(&raw, "rotor.blades"));
        apply(&mut raw, &Override::number("rotor.blades", 4.0)).unwrap();
        assert_eq!(raw.rotor.blades, Some(4));
        assert!(schema::given(&raw, "rotor.blades"));
        apply(&mut raw, &Override::number("equilibria.points", 10.0)).unwrap();
        assert_eq!(raw.equilibria.points, Some(10));
        set(&mut raw, "model.inflow", "\"quasi-static\"").unwrap();
        assert_eq!(raw.model.inflow, Some(InflowKind::QuasiStatic));
        set(&mut raw, "initial.flap_deg", "[1, 2.5]").unwrap();
        assert_eq!(raw.initial.flap_deg, Some(PerBlade::Each(vec![1.0, 2.5])));
        set(&mut raw, "preset", "\"pca2\"").unwrap();
        assert_eq!(raw.preset.as_deref(), Some("pca2"));
    }

    #[test]
    fn refusals_name_the_key_and_what_is_wrong() {
        let mut raw: RawConfig = toml::from_str("[maneuver]\nshaft_angle_deg = 4.0\n").unwrap();
        let key = |r| match r {
            Err(Refusal::Key(m)) => m,
            other => panic!("{other:?}"),
        };
        let ty = |r| match r {
            Err(Refusal::Type(m)) => m,
            other => panic!("{other:?}"),
        };
        let m = key(set(&mut raw, "maneuver.shaft_angle_deg.dip.depth", "1.0"));
        assert!(m.contains("`maneuver.shaft_angle_deg` is a number"), "{m}");
        let m = key(set(&mut raw, "rotor.radius_m.x", "1.0"));
        assert!(m.contains("`rotor.radius_m` takes a number"), "{m}");
        let m = key(set(&mut raw, "rotor.radus_m", "1.0"));
        assert!(
            m.starts_with("unknown key (did you mean `rotor.radius_m`?)"),
            "{m}"
        );
        assert!(
            m.contains("the keys in [rotor] are: blades, radius_m"),
            "{m}"
        );
        let m = key(set(&mut raw, "maneuver.no_such_key", "1.0"));
        assert!(m.contains("duration_s, shaft_angle_deg"), "{m}");
        key(set(&mut raw, "airfoil.files.path", "\"a.csv\""));
        key(set(&mut raw, "maneuver.shaft_angle_deg.nope", "1.0"));
        let m = ty(apply(&mut raw, &Override::number("rotor.blades", 2.5)));
        assert_eq!(m, "invalid type: floating point `2.5`, expected i64");
        let m = ty(set(&mut raw, "rotor.blades", "\"three\""));
        assert!(m.starts_with("invalid type: string \"three\""), "{m}");
        let m = ty(set(&mut raw, "model.inflow", "5"));
        assert!(
            m.contains("integer `5`") && m.contains("\"pitt-peters\""),
            "{m}"
        );
        let m = ty(set(&mut raw, "model.inflow", "\"pit-peters\""));
        assert!(m.starts_with("unknown variant `pit-peters`"), "{m}");
        let m = ty(set(&mut raw, "maneuver.airspeed_m_s.dip", "[1, 2, 3, 4]"));
        assert!(m.contains("found an array"), "{m}");
        // Nothing refused was stored.
        assert_eq!(raw.rotor.blades, None);
        assert_eq!(raw.model.inflow, None);
    }

    #[test]
    fn values_are_shown_as_toml() {
        let shown = |key: &str, text: &str| Override::parse(key, text).unwrap().value_text();
        assert_eq!(shown("a", "1e300"), "1e300");
        assert_eq!(shown("a", "95"), "95");
        assert_eq!(shown("a", "[1.0, 2]"), "[1.0, 2]");
        assert_eq!(shown("a", "\"x\""), "\"x\"");
        assert_eq!(
            shown("a", "{ t_s = [0.5], values = [4.0] }"),
            "{ t_s = [0.5], values = [4.0] }"
        );
        assert_eq!(
            Override::number("rotor.radius_m", -1.0).value_text(),
            "-1.0"
        );
        assert!(Override::parse("a", "[1,").is_err());
    }
}
