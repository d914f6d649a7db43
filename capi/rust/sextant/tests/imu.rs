//! The live IMU source over a pseudo-terminal playing an Xsens MTi (frames built by hand from
//! ../shared/docs/imu-protocols.md, as tests/unit/imu/frames.hpp does): poll, start/stop with a
//! closure on the reader thread, counters, errors.
use std::fs::File;
use std::io::Write;
use std::os::raw::{c_char, c_int};
use std::os::unix::io::FromRawFd;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::thread;
use std::time::{Duration, Instant};

use sextant::{ImuSample, ImuSource, Status};

extern "C" {
    fn posix_openpt(flags: c_int) -> c_int;
    fn grantpt(fd: c_int) -> c_int;
    fn unlockpt(fd: c_int) -> c_int;
    fn ptsname_r(fd: c_int, buf: *mut c_char, len: usize) -> c_int;
}

/// A pty master and its slave's name (the slave is opened by the code under test).
fn open_pty() -> (File, String) {
    const O_RDWR: c_int = 2;
    const O_NOCTTY: c_int = 0o400;
    let fd = unsafe { posix_openpt(O_RDWR | O_NOCTTY) };
    assert!(fd >= 0, "posix_openpt failed");
    assert_eq!(unsafe { grantpt(fd) }, 0);
    assert_eq!(unsafe { unlockpt(fd) }, 0);
    let mut name = [0 as c_char; 128];
    assert_eq!(unsafe { ptsname_r(fd, name.as_mut_ptr(), name.len()) }, 0);
    let slave = unsafe { std::ffi::CStr::from_ptr(name.as_ptr()) }.to_string_lossy().into_owned();
    (unsafe { File::from_raw_fd(fd) }, slave)
}

/// An Xbus MTData2 frame: counter, SampleTimeFine, acceleration, rate of turn.
fn xsens_frame(counter: u16, stf: u32, acc: [f32; 3], gyr: [f32; 3]) -> Vec<u8> {
    let mut p = Vec::new();
    p.extend_from_slice(&[0x10, 0x20, 2]);
    p.extend_from_slice(&counter.to_be_bytes());
    p.extend_from_slice(&[0x10, 0x60, 4]);
    p.extend_from_slice(&stf.to_be_bytes());
    p.extend_from_slice(&[0x40, 0x20, 12]);
    acc.iter().for_each(|v| p.extend_from_slice(&v.to_be_bytes()));
    p.extend_from_slice(&[0x80, 0x20, 12]);
    gyr.iter().for_each(|v| p.extend_from_slice(&v.to_be_bytes()));
    let mut f = vec![0xFA, 0xFF, 0x36, p.len() as u8];
    f.extend_from_slice(&p);
    let sum = f[1..].iter().fold(0u8, |a, b| a.wrapping_add(*b));
    f.push(0u8.wrapping_sub(sum));
    f
}

/// Writes frames at about 1 kHz (accel x = frame number) until `stop`.
fn simulate(mut master: File, stop: Arc<AtomicBool>) -> thread::JoinHandle<()> {
    thread::spawn(move || {
        let mut i = 0u32;
        while !stop.load(Ordering::Relaxed) && i < 60000 {
            let frame = xsens_frame(i as u16, i * 10, [i as f32, 0.0, 9.81], [0.25, -0.5, 1.0]);
            if master.write_all(&frame).is_err() {
                return;
            }
            i += 1;
            thread::sleep(Duration::from_millis(1));
        }
    })
}

fn consecutive(samples: &[ImuSample]) -> bool {
    samples.windows(2).all(|w| w[1].accel[0] == w[0].accel[0] + 1.0 && w[1].t_ns > w[0].t_ns)
}

#[test]
fn reads_a_simulated_xsens_by_poll_and_by_closure() {
    let (master, slave) = open_pty();
    let stop = Arc::new(AtomicBool::new(false));
    let device = simulate(master, Arc::clone(&stop));
    let spec = format!("serial:{slave}?protocol=xsens&baud=921600");
    let mut source = ImuSource::open(&spec, None).unwrap();
    assert!(source.description().contains("xsens"), "{}", source.description());

    let mut polled = Vec::new();
    let deadline = Instant::now() + Duration::from_secs(5);
    while polled.len() < 50 && Instant::now() < deadline {
        match source.poll(100, |s| polled.push(*s)) {
            Ok(_) => {}
            Err(e) if e.status == Status::Timeout => {}
            Err(e) => panic!("{e}"),
        }
    }
    assert!(polled.len() >= 50, "{} samples polled", polled.len());

    let started = Arc::new(Mutex::new(Vec::new()));
    let sink = Arc::clone(&started);
    source.start(move |s| sink.lock().unwrap().push(*s)).unwrap();
    assert_eq!(source.start(|_| {}).unwrap_err().status, Status::Busy);
    assert_eq!(source.poll(0, |_| {}).unwrap_err().status, Status::Busy);
    let deadline = Instant::now() + Duration::from_secs(5);
    while started.lock().unwrap().len() < 200 && Instant::now() < deadline {
        thread::sleep(Duration::from_millis(10));
    }
    source.stop().unwrap();
    let from_thread = started.lock().unwrap().clone();
    assert!(from_thread.len() >= 200, "{} samples from the reader thread", from_thread.len());

    let mut all = polled.clone();
    all.extend_from_slice(&from_thread);
    assert!(consecutive(&all), "every sample once, in order");
    let counters = source.counters().unwrap();
    let get = |name: &str| counters.iter().find(|c| c.0 == name).map(|c| c.1);
    assert_eq!(get("delivered"), Some(all.len() as u64));
    assert_eq!(get("running"), Some(0));
    assert_eq!(get("frames_bad_checksum"), Some(0));

    source.start(|_| {}).unwrap(); // dropped while started: the drop joins the reader first
    drop(source);
    stop.store(true, Ordering::Relaxed);
    device.join().unwrap();
}

#[test]
fn a_missing_device_is_not_found_and_named() {
    let e = ImuSource::open("serial:/nonexistent/ttyIMU?protocol=xsens", None).err().unwrap();
    assert_eq!(e.status, Status::NotFound);
    assert!(e.message.contains("/nonexistent/ttyIMU"), "{e}");
    assert_eq!(ImuSource::open("telepathy:/dev/null", None).err().unwrap().status, Status::InvalidArgument);
}
