//! Captures: a pcap or recording as the engine's inputs (scans and IMU samples in file order,
//! with the recording's metadata), and running one end to end with a closure per result.
use std::ffi::{CStr, CString};
use std::os::raw::{c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::{self, NonNull};

use sextant_sys as sys;

use crate::config::Config;
use crate::error::{c_string, check, Result, Status};
use crate::odometry::{OdometryCounters, OdometryResult};
use crate::scan::{Point, Scan};
use crate::ImuSample;

/// One thing a capture yields.
#[derive(Debug)]
pub enum Event {
    Imu(ImuSample),
    Scan(Scan),
}

/// How a capture is read (every field has the C default).
#[derive(Debug, Clone, Default)]
pub struct CaptureOptions {
    /// LiDAR model ("VLP-16", "mid360", ...); None = the metadata's, else detected.
    pub sensor_model: Option<String>,
    /// Velodyne calibration file; None = the metadata's, else built-in.
    pub calibration_path: Option<String>,
    /// The LiDAR stream "address:port"; None = the metadata's, else the first.
    pub lidar_stream: Option<String>,
    /// Scans only (IMU samples counted as ignored).
    pub lidar_only: bool,
    /// Recorder IMU stream to use.
    pub imu_stream_id: u32,
}

/// The C options plus the strings they point into (alive as long as this value).
struct COptions {
    raw: sys::sextant_capture_options,
    _strings: Vec<CString>,
}

fn c_options(options: &CaptureOptions) -> Result<COptions> {
    // SAFETY: plain data; _init fills it.
    let mut raw: sys::sextant_capture_options = unsafe { std::mem::zeroed() };
    unsafe { sys::sextant_capture_options_init(&mut raw) };
    let mut strings = Vec::new();
    let mut text = |value: &Option<String>, what: &str| -> Result<*const std::os::raw::c_char> {
        match value {
            None => Ok(ptr::null()),
            Some(v) => {
                let c = c_string(v, what)?;
                let p = c.as_ptr();
                strings.push(c);
                Ok(p)
            }
        }
    };
    raw.sensor_model = text(&options.sensor_model, "sensor_model")?;
    raw.calibration_path = text(&options.calibration_path, "calibration_path")?;
    raw.lidar_stream = text(&options.lidar_stream, "lidar_stream")?;
    raw.lidar_only = i32::from(options.lidar_only);
    raw.imu_stream_id = options.imu_stream_id;
    Ok(COptions { raw, _strings: strings })
}

/// An open capture; iterate it for its events (the iterator ends after the last event or after
/// an error, which it yields once). Send, not Sync.
pub struct Capture {
    raw: NonNull<sys::sextant_capture>,
    done: bool,
}

// SAFETY: no thread affinity; &mut self serialises use.
unsafe impl Send for Capture {}

impl Capture {
    /// Opens a capture with the default options.
    pub fn open(path: &str) -> Result<Capture> {
        Capture::open_with(path, &CaptureOptions::default())
    }

    pub fn open_with(path: &str, options: &CaptureOptions) -> Result<Capture> {
        let p = c_string(path, "path")?;
        let o = c_options(options)?;
        let mut raw = ptr::null_mut();
        check(unsafe { sys::sextant_capture_open(p.as_ptr(), &o.raw, &mut raw) })?;
        Ok(Capture { raw: NonNull::new(raw).expect("capture open gave NULL"), done: false })
    }

    /// The engine settings the recording's metadata implies (key, value), for `Config::set`.
    pub fn settings(&self) -> Result<Vec<(String, String)>> {
        // SAFETY: plain data.
        let mut info: sys::sextant_capture_info = unsafe { std::mem::zeroed() };
        info.size = std::mem::size_of::<sys::sextant_capture_info>();
        check(unsafe { sys::sextant_capture_get_info(self.raw.as_ptr(), &mut info) })?;
        (0..info.setting_count)
            .map(|i| {
                let (mut k, mut v) = (ptr::null(), ptr::null());
                check(unsafe { sys::sextant_capture_setting(self.raw.as_ptr(), i, &mut k, &mut v) })?;
                let text = |p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
                Ok((text(k), text(v)))
            })
            .collect()
    }

    /// Every counter (or only the non-zero discard counters) by name.
    pub fn counters(&self, discards_only: bool) -> Result<Vec<(&'static str, u64)>> {
        let mut count = 0usize;
        let flag = i32::from(discards_only);
        check(unsafe { sys::sextant_capture_counters(self.raw.as_ptr(), flag, ptr::null_mut(), 0, &mut count) })?;
        let mut raw = vec![sys::sextant_counter { name: ptr::null(), count: 0 }; count];
        check(unsafe { sys::sextant_capture_counters(self.raw.as_ptr(), flag, raw.as_mut_ptr(), raw.len(), &mut count) })?;
        // SAFETY: counter names are static storage in the library.
        Ok(raw.iter().map(|c| (unsafe { CStr::from_ptr(c.name) }.to_str().unwrap_or("?"), c.count)).collect())
    }

    fn next_event(&mut self) -> Result<Option<Event>> {
        // SAFETY: plain data.
        let mut e: sys::sextant_capture_event = unsafe { std::mem::zeroed() };
        e.size = std::mem::size_of::<sys::sextant_capture_event>();
        match check(unsafe { sys::sextant_capture_next(self.raw.as_ptr(), &mut e) }) {
            Err(err) if err.status == Status::EndOfStream => return Ok(None),
            Err(err) => return Err(err),
            Ok(()) => {}
        }
        if e.kind == sys::SEXTANT_EVENT_SCAN as i32 {
            Ok(Scan::from_raw(e.scan).map(Event::Scan))
        } else {
            Ok(Some(Event::Imu(e.imu)))
        }
    }
}

impl Iterator for Capture {
    type Item = Result<Event>;
    fn next(&mut self) -> Option<Result<Event>> {
        if self.done {
            return None;
        }
        let next = self.next_event().transpose();
        if !matches!(next, Some(Ok(_))) {
            self.done = true;
        }
        next
    }
}

impl Drop for Capture {
    fn drop(&mut self) {
        unsafe { sys::sextant_capture_destroy(self.raw.as_ptr()) }
    }
}

/// What the state closure of `run_capture` returns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    Continue,
    Stop,
}

type StateFn<'a> = dyn FnMut(&OdometryResult, &[Point]) -> Flow + 'a;

/// Calls the closure behind `user_data`; a panic stops the run instead of unwinding into C.
unsafe extern "C" fn state_trampoline(user_data: *mut c_void, result: *const sys::sextant_odometry_result,
                                      points: *const Point, count: usize) -> c_int {
    let state = &mut *(user_data as *mut (&mut StateFn<'_>, bool));
    let slice = if points.is_null() { &[][..] } else { std::slice::from_raw_parts(points, count) };
    // A copy without the C string pointer: a closure may keep the result beyond the call.
    let mut copy = Box::new(*result);
    let _ = crate::odometry::take_reason(&mut copy);
    match catch_unwind(AssertUnwindSafe(|| (state.0)(&copy, slice))) {
        Ok(Flow::Continue) => 0,
        Ok(Flow::Stop) => 1,
        Err(_) => {
            state.1 = true;
            1
        }
    }
}

/// Runs the odometry over a whole capture: the metadata's settings fill in what `config` was not
/// given; `on_result` gets each scan's state and deskewed points (return `Flow::Stop` to end
/// early). Returns the engine's counters. A panic in the closure ends the run with an error.
pub fn run_capture<F>(path: &str, options: &CaptureOptions, config: &Config, mut on_result: F) -> Result<OdometryCounters>
where
    F: FnMut(&OdometryResult, &[Point]) -> Flow,
{
    let p = c_string(path, "path")?;
    let o = c_options(options)?;
    let mut counters = crate::odometry::zeroed_counters();
    let mut state: (&mut StateFn<'_>, bool) = (&mut on_result, false);
    let user_data = &mut state as *mut _ as *mut c_void;
    let status = unsafe {
        sys::sextant_run_capture(p.as_ptr(), &o.raw, config.as_ptr(), Some(state_trampoline), user_data, &mut counters)
    };
    check(status)?;
    if state.1 {
        return Err(crate::error::Error { status: Status::Internal, message: "run_capture: the result closure panicked".into() });
    }
    Ok(counters)
}
