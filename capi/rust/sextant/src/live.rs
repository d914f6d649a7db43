//! Live odometry (`sextant_live`): UDP LiDAR and IMU sources read on the library's receiving
//! threads, the engine on the thread calling `poll`, outputs handed to a closure.
use std::ffi::CString;
use std::os::raw::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::{self, NonNull};

use sextant_sys as sys;

use crate::config::{Config, LogFn};
use crate::error::{c_string, check, Error, Result, Status};
use crate::odometry::{OdometryResult, Pose};
use crate::scan::Point;

/// Settings of a live run (docs/c-api.md, "Live odometry"); `Default` is the C defaults.
#[derive(Clone, Debug)]
pub struct LiveOptions {
    /// LiDAR UDP ports, "[ADDR:]PORT" (port 0: any free port, see `Live::port`).
    pub udp: Vec<String>,
    /// IMU sources: "serial:...", "hid:...", or "udp:[ADDR:]PORT" for Sextant IMU records.
    pub imu: Vec<String>,
    /// LiDAR model ("VLP-16", "mid360", ...); "" = detect.
    pub sensor_model: String,
    /// Record everything received into this file; "" = no recording.
    pub record_path: String,
    /// Scans waiting for the engine before the oldest is dropped.
    pub max_queued_scans: u32,
    /// Also deliver a pose after every IMU sample once initialized.
    pub imu_rate_poses: bool,
}

impl Default for LiveOptions {
    fn default() -> LiveOptions {
        let c = c_defaults();
        LiveOptions {
            udp: Vec::new(),
            imu: Vec::new(),
            sensor_model: String::new(),
            record_path: String::new(),
            max_queued_scans: c.max_queued_scans,
            imu_rate_poses: c.imu_rate_poses != 0,
        }
    }
}

fn c_defaults() -> sys::sextant_live_options {
    // SAFETY: plain data; init fills every field.
    let mut c: sys::sextant_live_options = unsafe { std::mem::zeroed() };
    unsafe { sys::sextant_live_options_init(&mut c) };
    c
}

/// One output of `Live::poll`, valid during the closure call.
pub enum LiveOutput<'a> {
    /// A scan was processed: its full result (with health) and deskewed points.
    ScanPose { result: &'a OdometryResult, deskewed: &'a [Point], received_ns: i64, latency_ms: f64 },
    /// The IMU-rate pose after a sample (`imu_rate_poses`).
    ImuPose { pose: Pose, received_ns: i64, latency_ms: f64 },
    /// A sensor lost or back: `kind` is the C `SEXTANT_LIVE_*` value (2-5), `received_ns` when noticed.
    Sensor { kind: i32, received_ns: i64 },
}

/// Counters of a live run, latency median and p99 included.
pub type LiveStats = sys::sextant_live_stats;

type OutputFn<'a> = dyn FnMut(LiveOutput<'_>) + 'a;

unsafe extern "C" fn output_trampoline(user_data: *mut c_void, output: *const sys::sextant_live_output) {
    let state = &mut *(user_data as *mut (&mut OutputFn<'_>, bool));
    let o = &*output;
    let item = match o.kind as u32 {
        sys::SEXTANT_LIVE_SCAN_POSE => {
            let deskewed = if o.deskewed.is_null() { &[][..] } else { std::slice::from_raw_parts(o.deskewed, o.deskewed_count) };
            LiveOutput::ScanPose { result: &*o.result, deskewed, received_ns: o.received_ns, latency_ms: o.latency_ms }
        }
        sys::SEXTANT_LIVE_IMU_POSE => LiveOutput::ImuPose { pose: o.pose, received_ns: o.received_ns, latency_ms: o.latency_ms },
        _ => LiveOutput::Sensor { kind: o.kind, received_ns: o.received_ns },
    };
    if catch_unwind(AssertUnwindSafe(|| (state.0)(item))).is_err() {
        state.1 = true;
    }
}

/// A live run. Send (it may move to another thread), not Sync: `poll` drives the engine; `stop`
/// and `stats` take `&self` (the C side allows them from any thread).
pub struct Live {
    raw: NonNull<sys::sextant_live>,
    _log: Option<LogFn>, // the config's log closure, also called from the receiving threads
}

// SAFETY: no thread affinity; &mut self serialises poll; the log closure is Send + Sync.
unsafe impl Send for Live {}

impl Live {
    /// A live run with `config`'s engine settings and log closure; nothing is opened yet.
    pub fn new(options: &LiveOptions, config: &Config) -> Result<Live> {
        let udp: Vec<CString> = options.udp.iter().map(|s| c_string(s, "udp")).collect::<Result<_>>()?;
        let imu: Vec<CString> = options.imu.iter().map(|s| c_string(s, "imu")).collect::<Result<_>>()?;
        let udp_ptrs: Vec<*const c_char> = udp.iter().map(|s| s.as_ptr()).collect();
        let imu_ptrs: Vec<*const c_char> = imu.iter().map(|s| s.as_ptr()).collect();
        let model = c_string(&options.sensor_model, "sensor_model")?;
        let record = c_string(&options.record_path, "record_path")?;
        // SAFETY: plain data; init fills every field.
        let mut decode: sys::sextant_capture_options = unsafe { std::mem::zeroed() };
        unsafe { sys::sextant_capture_options_init(&mut decode) };
        decode.sensor_model = model.as_ptr();
        let mut c = c_defaults();
        c.udp = if udp_ptrs.is_empty() { ptr::null() } else { udp_ptrs.as_ptr() };
        c.udp_count = udp_ptrs.len();
        c.imu = if imu_ptrs.is_empty() { ptr::null() } else { imu_ptrs.as_ptr() };
        c.imu_count = imu_ptrs.len();
        c.decode = &decode;
        c.record_path = record.as_ptr();
        c.max_queued_scans = options.max_queued_scans;
        c.imu_rate_poses = i32::from(options.imu_rate_poses);
        let mut raw = ptr::null_mut();
        check(unsafe { sys::sextant_live_create(&c, config.as_ptr(), &mut raw) })?;
        Ok(Live { raw: NonNull::new(raw).expect("live create gave NULL"), _log: config.log.clone() })
    }

    /// Opens every source and starts receiving (`Status::Busy` for a port in use or a second start).
    pub fn start(&mut self) -> Result<()> {
        check(unsafe { sys::sextant_live_start(self.raw.as_ptr()) })
    }

    /// Runs the engine on this thread for up to `timeout_ms` and hands each output to `on_output`;
    /// how many. `Status::Timeout` when nothing came, `Status::EndOfStream` once stopped and drained.
    pub fn poll<F: FnMut(LiveOutput<'_>)>(&mut self, timeout_ms: i32, mut on_output: F) -> Result<usize> {
        let mut state: (&mut OutputFn<'_>, bool) = (&mut on_output, false);
        let user_data = &mut state as *mut _ as *mut c_void;
        let mut delivered = 0usize;
        check(unsafe {
            sys::sextant_live_poll(self.raw.as_ptr(), timeout_ms, Some(output_trampoline), user_data, &mut delivered)
        })?;
        if state.1 {
            return Err(Error { status: Status::Internal, message: "Live::poll: the closure panicked".into() });
        }
        Ok(delivered)
    }

    /// Stops receiving; `poll` then drains and ends with `Status::EndOfStream`.
    pub fn stop(&self) -> Result<()> {
        check(unsafe { sys::sextant_live_stop(self.raw.as_ptr()) })
    }

    /// Counters so far (drops, latency median / p99, sensor losses, ...).
    pub fn stats(&self) -> Result<LiveStats> {
        // SAFETY: plain data; all-zero is valid.
        let mut s: LiveStats = unsafe { std::mem::zeroed() };
        s.size = std::mem::size_of::<LiveStats>();
        check(unsafe { sys::sextant_live_stats_get(self.raw.as_ptr(), &mut s) })?;
        Ok(s)
    }

    /// The local port bound for UDP endpoint `index` (the udp entries, then the "udp:" IMU entries).
    pub fn port(&self, index: usize) -> Result<u16> {
        let mut port = 0u16;
        check(unsafe { sys::sextant_live_port(self.raw.as_ptr(), index, &mut port) })?;
        Ok(port)
    }
}

impl Drop for Live {
    fn drop(&mut self) {
        unsafe { sys::sextant_live_destroy(self.raw.as_ptr()) }
    }
}
