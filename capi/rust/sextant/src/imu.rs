//! Live IMUs (serial Xsens / MIP, USB HID), opened from the same source strings as
//! `sextant record --imu`: read by `poll` on your thread, or by `start` on the source's own
//! reader thread, which calls your closure per sample.
use std::ffi::CStr;
use std::os::raw::c_void;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::{self, NonNull};
use std::sync::atomic::{AtomicBool, Ordering};

use sextant_sys as sys;

use crate::config::{Config, LogFn};
use crate::error::{c_string, check, Error, Result, Status};
use crate::ImuSample;

/// What the reader thread calls: the boxed closure and whether it panicked.
struct Started {
    on_sample: Box<dyn FnMut(&ImuSample) + Send>,
    panicked: AtomicBool,
}

unsafe extern "C" fn started_trampoline(user_data: *mut c_void, sample: *const sys::sextant_imu_sample) {
    let state = &mut *(user_data as *mut Started);
    let s = &*sample;
    if catch_unwind(AssertUnwindSafe(|| (state.on_sample)(s))).is_err() {
        state.panicked.store(true, Ordering::Relaxed);
    }
}

type PollFn<'a> = dyn FnMut(&ImuSample) + 'a;

unsafe extern "C" fn poll_trampoline(user_data: *mut c_void, sample: *const sys::sextant_imu_sample) {
    let state = &mut *(user_data as *mut (&mut PollFn<'_>, bool));
    let s = &*sample;
    if catch_unwind(AssertUnwindSafe(|| (state.0)(s))).is_err() {
        state.1 = true;
    }
}

/// A live IMU. Send (it may move to another thread), not Sync (one thread drives it). The
/// closure given to `start` runs on the source's reader thread, hence `Send + 'static`.
pub struct ImuSource {
    raw: NonNull<sys::sextant_imu_source>,
    started: Option<Box<Started>>, // freed only after the reader thread is joined
    _log: Option<LogFn>,           // the config's log closure, called from whichever thread reads
}

// SAFETY: no thread affinity; &mut self serialises use; the closures are Send.
unsafe impl Send for ImuSource {}

impl ImuSource {
    /// Opens the device `spec` names, e.g. "serial:/dev/ttyUSB0?protocol=xsens&baud=921600",
    /// "hid:0483:5750". `config` supplies the log closure (None: silent).
    pub fn open(spec: &str, config: Option<&Config>) -> Result<ImuSource> {
        let s = c_string(spec, "spec")?;
        let mut raw = ptr::null_mut();
        let c = config.map_or(ptr::null(), |c| c.as_ptr());
        check(unsafe { sys::sextant_imu_source_open(s.as_ptr(), c, &mut raw) })?;
        let log = config.and_then(|c| c.log.clone());
        Ok(ImuSource { raw: NonNull::new(raw).expect("imu open gave NULL"), started: None, _log: log })
    }

    /// E.g. "serial:/dev/ttyUSB0 (xsens, 921600 baud)".
    pub fn description(&self) -> String {
        let mut d = ptr::null();
        if check(unsafe { sys::sextant_imu_source_description(self.raw.as_ptr(), &mut d) }).is_err() {
            return String::new();
        }
        unsafe { CStr::from_ptr(d) }.to_string_lossy().into_owned()
    }

    /// Reads on this thread: waits up to `timeout_ms` and hands each completed sample to
    /// `on_sample`; how many. `Status::Timeout` when none, `Status::Busy` while started.
    pub fn poll<F: FnMut(&ImuSample)>(&mut self, timeout_ms: i32, mut on_sample: F) -> Result<usize> {
        let mut state: (&mut PollFn<'_>, bool) = (&mut on_sample, false);
        let user_data = &mut state as *mut _ as *mut c_void;
        let mut delivered = 0usize;
        check(unsafe {
            sys::sextant_imu_source_poll(self.raw.as_ptr(), timeout_ms, Some(poll_trampoline), user_data, &mut delivered)
        })?;
        if state.1 {
            return Err(Error { status: Status::Internal, message: "ImuSource::poll: the closure panicked".into() });
        }
        Ok(delivered)
    }

    /// Starts the reader thread, which calls `on_sample` for every sample until `stop` or drop.
    /// `Status::Busy` when already started.
    pub fn start<F: FnMut(&ImuSample) + Send + 'static>(&mut self, on_sample: F) -> Result<()> {
        if self.started.is_some() {
            return Err(Error { status: Status::Busy, message: "ImuSource::start: already started".into() });
        }
        let mut state = Box::new(Started { on_sample: Box::new(on_sample), panicked: AtomicBool::new(false) });
        let user_data = &mut *state as *mut Started as *mut c_void;
        check(unsafe { sys::sextant_imu_source_start(self.raw.as_ptr(), Some(started_trampoline), user_data) })?;
        self.started = Some(state);
        Ok(())
    }

    /// Stops the reader thread (no call of the closure after this returns) and frees the closure.
    /// The source's error if reading ended because the device could not go on.
    pub fn stop(&mut self) -> Result<()> {
        let result = check(unsafe { sys::sextant_imu_source_stop(self.raw.as_ptr()) });
        // The C side has joined the reader (stop is refused only from the callback, which cannot
        // reach &mut self): the closure is no longer in use.
        let panicked = self.started.take().map_or(false, |s| s.panicked.load(Ordering::Relaxed));
        result?;
        if panicked {
            return Err(Error { status: Status::Internal, message: "ImuSource: the closure panicked".into() });
        }
        Ok(())
    }

    /// Every counter by name ("samples", "delivered", "disconnects", "frames_bad_checksum", ...).
    /// Callable while started.
    pub fn counters(&self) -> Result<Vec<(&'static str, u64)>> {
        let mut count = 0usize;
        check(unsafe { sys::sextant_imu_source_counters(self.raw.as_ptr(), ptr::null_mut(), 0, &mut count) })?;
        let mut raw = vec![sys::sextant_counter { name: ptr::null(), count: 0 }; count];
        check(unsafe { sys::sextant_imu_source_counters(self.raw.as_ptr(), raw.as_mut_ptr(), raw.len(), &mut count) })?;
        // SAFETY: counter names are static storage in the library.
        Ok(raw.iter().map(|c| (unsafe { CStr::from_ptr(c.name) }.to_str().unwrap_or("?"), c.count)).collect())
    }
}

impl Drop for ImuSource {
    fn drop(&mut self) {
        // Destroy joins the reader thread first; only then is the closure freed (field drop).
        unsafe { sys::sextant_imu_source_destroy(self.raw.as_ptr()) }
    }
}
