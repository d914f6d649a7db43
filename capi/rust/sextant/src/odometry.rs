//! The LiDAR-inertial odometry engine.
use std::ffi::CStr;
use std::ptr::{self, NonNull};

use sextant_sys as sys;

use crate::config::{Config, LogFn};
use crate::error::{check, Result};
use crate::scan::{Point, Scan};
use crate::ImuSample;

/// A pose world <- body: `t_ns`, `rotation_wxyz` (unit quaternion), `position` (m).
pub type Pose = sys::sextant_pose;
/// The state at a scan end with the scan's health (see docs/c-api.md). Its `divergence_reason`
/// pointer is always NULL on the Rust side (the C string would dangle after the next pop): use
/// `Odometry::divergence_reason` (`run_capture`'s closure has the `diverged` flag only).
pub type OdometryResult = sys::sextant_odometry_result;
/// Counts of everything the engine discarded, by reason.
pub type OdometryCounters = sys::sextant_odometry_counters;

/// The engine. Send (it may move to another thread), not Sync (one thread drives it).
pub struct Odometry {
    raw: NonNull<sys::sextant_odometry>,
    last_reason: String, // divergence_reason of the last popped result
    _log: Option<LogFn>, // keeps the config's log closure alive as long as the engine calls it
}

// SAFETY: no thread affinity; &mut self serialises use; the log closure is Send + Sync.
unsafe impl Send for Odometry {}

impl Odometry {
    /// An engine with the settings and log closure of `config` (copied).
    pub fn new(config: &Config) -> Result<Odometry> {
        let mut raw = ptr::null_mut();
        check(unsafe { sys::sextant_odometry_create(config.as_ptr(), &mut raw) })?;
        Ok(Odometry {
            raw: NonNull::new(raw).expect("odometry create gave NULL"),
            last_reason: String::new(),
            _log: config.log.clone(),
        })
    }

    /// Adds an IMU sample (time order).
    pub fn push_imu(&mut self, sample: &ImuSample) -> Result<()> {
        check(unsafe { sys::sextant_odometry_push_imu(self.raw.as_ptr(), sample) })
    }

    /// Queues a scan; it is processed once IMU data covers its end.
    pub fn push_scan(&mut self, scan: &Scan) -> Result<()> {
        check(unsafe { sys::sextant_odometry_push_scan(self.raw.as_ptr(), scan.as_ptr()) })
    }

    /// The oldest unread result, if any (boxed: it holds the 24 × 24 covariance).
    pub fn pop_result(&mut self) -> Result<Option<Box<OdometryResult>>> {
        // SAFETY: plain data; all-zero is valid.
        let mut result: Box<OdometryResult> = Box::new(unsafe { std::mem::zeroed() });
        result.size = std::mem::size_of::<OdometryResult>();
        let mut has = 0;
        check(unsafe { sys::sextant_odometry_pop_result(self.raw.as_ptr(), &mut *result, &mut has) })?;
        if has == 0 {
            return Ok(None);
        }
        // SAFETY: engine-owned, valid until the next pop; copied now and the pointer cleared.
        self.last_reason = unsafe { take_reason(&mut result) };
        Ok(Some(result))
    }

    /// What diverged at the last popped result ("" when nothing did; see `OdometryResult::diverged`).
    pub fn divergence_reason(&self) -> &str {
        &self.last_reason
    }

    /// Drains the ready results.
    pub fn results(&mut self) -> impl Iterator<Item = Box<OdometryResult>> + '_ {
        std::iter::from_fn(move || self.pop_result().ok().flatten())
    }

    /// The deskewed points of the last popped result.
    pub fn deskewed_points(&self) -> &[Point] {
        let (mut points, mut count) = (ptr::null(), 0usize);
        let _ = check(unsafe { sys::sextant_odometry_deskewed_points(self.raw.as_ptr(), &mut points, &mut count) });
        if points.is_null() {
            return &[];
        }
        // SAFETY: owned by the engine until the next pop (which needs &mut self).
        unsafe { std::slice::from_raw_parts(points, count) }
    }

    /// The IMU-rate pose (an error before initialization).
    pub fn imu_pose(&self) -> Result<Pose> {
        let mut pose = Pose { t_ns: 0, rotation_wxyz: [1.0, 0.0, 0.0, 0.0], position: [0.0; 3] };
        check(unsafe { sys::sextant_odometry_imu_pose(self.raw.as_ptr(), &mut pose) })?;
        Ok(pose)
    }

    /// Whether static initialization succeeded, and if not, why.
    pub fn initialized(&self) -> Result<(bool, String)> {
        let (mut done, mut reason) = (0, ptr::null());
        check(unsafe { sys::sextant_odometry_initialized(self.raw.as_ptr(), &mut done, &mut reason) })?;
        Ok((done != 0, unsafe { CStr::from_ptr(reason) }.to_string_lossy().into_owned()))
    }

    /// The local map's points (x, y, z; world frame, metres), in insertion order. The map
    /// changes only when a push processes a scan; empty before the first.
    pub fn map_points(&self) -> Result<Vec<[f32; 3]>> {
        let mut count = 0usize;
        check(unsafe { sys::sextant_odometry_map_points(self.raw.as_ptr(), ptr::null_mut(), 0, &mut count) })?;
        let mut points = vec![[0.0f32; 3]; count];
        if count == 0 {
            return Ok(points);
        }
        // SAFETY: [f32; 3] is 3 contiguous floats; the buffer holds `count` of them.
        let xyz = points.as_mut_ptr() as *mut f32;
        check(unsafe { sys::sextant_odometry_map_points(self.raw.as_ptr(), xyz, points.len(), &mut count) })?;
        points.truncate(count);
        Ok(points)
    }

    /// Discard counters.
    pub fn counters(&self) -> Result<OdometryCounters> {
        let mut c = zeroed_counters();
        check(unsafe { sys::sextant_odometry_get_counters(self.raw.as_ptr(), &mut c) })?;
        Ok(c)
    }
}

/// Counters with `size` set and every count 0.
pub(crate) fn zeroed_counters() -> OdometryCounters {
    // SAFETY: plain integers; all-zero is valid.
    let mut c: OdometryCounters = unsafe { std::mem::zeroed() };
    c.size = std::mem::size_of::<OdometryCounters>();
    c
}

/// Copies the result's divergence reason and clears the pointer (which would dangle later).
/// SAFETY: the pointer is NULL or a valid C string for the duration of the call.
pub(crate) unsafe fn take_reason(result: &mut OdometryResult) -> String {
    let reason = result.divergence_reason;
    result.divergence_reason = ptr::null();
    if reason.is_null() {
        return String::new();
    }
    CStr::from_ptr(reason).to_string_lossy().into_owned()
}

impl Drop for Odometry {
    fn drop(&mut self) {
        unsafe { sys::sextant_odometry_destroy(self.raw.as_ptr()) }
    }
}
