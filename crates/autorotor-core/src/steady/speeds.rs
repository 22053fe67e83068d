//! A range of rotor speeds and its scan: where the steady analyses look for
//! equilibria (the free autorotation, the equilibrium map, the trim to a
//! lift).

use crate::model::units::rpm_to_rad_s;

/// Rotor speeds from `lo` to `hi`, scanned at `points` evenly spaced speeds
/// (both ends included). Valid by construction: 0 < lo < hi, both finite,
/// at least 2 points. SI inside (rad/s); [`SpeedRange::from_rpm`] at the
/// edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedRange {
    lo_rad_s: f64,
    hi_rad_s: f64,
    points: usize,
}

/// Why rotor speeds are not a [`SpeedRange`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpeedRangeError {
    /// The ends are not 0 < lo < hi, both finite.
    #[error(
        "rotor speeds from {lo_rad_s} to {hi_rad_s} rad/s are not a range: they must be finite \
         with 0 < lo < hi"
    )]
    Ends {
        /// Low end given, rad/s.
        lo_rad_s: f64,
        /// High end given, rad/s.
        hi_rad_s: f64,
    },
    /// Fewer than 2 points.
    #[error("{points} rotor speeds: a scan needs at least 2")]
    Points {
        /// Points given.
        points: usize,
    },
}

impl SpeedRange {
    /// Rotor speeds from `lo_rad_s` to `hi_rad_s` at `points` speeds.
    pub fn new(lo_rad_s: f64, hi_rad_s: f64, points: usize) -> Result<SpeedRange, SpeedRangeError> {
        if !(lo_rad_s.is_finite() && hi_rad_s.is_finite() && 0.0 < lo_rad_s && lo_rad_s < hi_rad_s)
        {
            return Err(SpeedRangeError::Ends { lo_rad_s, hi_rad_s });
        }
        if points < 2 {
            return Err(SpeedRangeError::Points { points });
        }
        Ok(SpeedRange {
            lo_rad_s,
            hi_rad_s,
            points,
        })
    }

    /// Rotor speeds from `lo_rpm` to `hi_rpm` (revolutions per minute) at
    /// `points` speeds.
    pub fn from_rpm(
        lo_rpm: f64,
        hi_rpm: f64,
        points: usize,
    ) -> Result<SpeedRange, SpeedRangeError> {
        SpeedRange::new(rpm_to_rad_s(lo_rpm), rpm_to_rad_s(hi_rpm), points)
    }

    /// The low end, rad/s.
    pub fn lo_rad_s(&self) -> f64 {
        self.lo_rad_s
    }

    /// The high end, rad/s.
    pub fn hi_rad_s(&self) -> f64 {
        self.hi_rad_s
    }

    /// The number of speeds scanned.
    pub fn points(&self) -> usize {
        self.points
    }

    /// The same range scanned at `points` speeds.
    pub fn with_points(self, points: usize) -> Result<SpeedRange, SpeedRangeError> {
        SpeedRange::new(self.lo_rad_s, self.hi_rad_s, points)
    }

    /// The same range scanned at no fewer than `points` speeds.
    pub fn with_at_least(self, points: usize) -> SpeedRange {
        SpeedRange {
            points: self.points.max(points),
            ..self
        }
    }

    /// Whether `omega_rad_s` lies in the range (ends included).
    pub fn contains(&self, omega_rad_s: f64) -> bool {
        self.lo_rad_s <= omega_rad_s && omega_rad_s <= self.hi_rad_s
    }

    /// The scanned speeds, rad/s, increasing: lo + (hi − lo)·k/(n − 1) for
    /// k = 0 … n − 1.
    pub fn speeds_rad_s(&self) -> Vec<f64> {
        let (lo, hi, n) = (self.lo_rad_s, self.hi_rad_s, self.points);
        (0..n)
            .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_checked_and_scanned_evenly() {
        let r = SpeedRange::new(10.0, 20.0, 3).unwrap();
        assert_eq!(r.speeds_rad_s(), vec![10.0, 15.0, 20.0]);
        assert!(r.contains(10.0) && r.contains(20.0) && !r.contains(20.5));
        assert_eq!(r.with_at_least(5).points(), 5);
        assert_eq!(r.with_at_least(2).points(), 3);
        assert_eq!(r.with_points(4).unwrap().speeds_rad_s().len(), 4);
        assert!(r.with_points(1).is_err());
        let rpm = SpeedRange::from_rpm(300.0, 600.0, 2).unwrap();
        assert_eq!(rpm.lo_rad_s(), rpm_to_rad_s(300.0));
        assert_eq!(rpm.hi_rad_s(), rpm_to_rad_s(600.0));
        for (lo, hi) in [
            (0.0, 1.0),
            (-1.0, 1.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, f64::INFINITY),
            (f64::NAN, 1.0),
        ] {
            let e = SpeedRange::new(lo, hi, 5).unwrap_err();
            assert!(matches!(e, SpeedRangeError::Ends { .. }), "{lo} {hi}");
        }
        let e = SpeedRange::new(1.0, 2.0, 1).unwrap_err();
        assert_eq!(e.to_string(), "1 rotor speeds: a scan needs at least 2");
    }
}
