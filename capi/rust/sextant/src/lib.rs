//! Safe Rust API of the Sextant LiDAR-inertial odometry SDK, over its C ABI (`sextant-sys`).
//!
//! Owned handles free themselves on drop; every fallible call returns `Result<_, Error>` with the
//! library's status and message; closures become C callbacks through trampolines (boxed, freed
//! with the last object using them). Types are `Send` where the C side allows moving a handle
//! between threads and `Sync` only for read-only scans.
//!
//! ```no_run
//! let mut config = sextant::Config::new()?;
//! config.set("filter_size_surf", "0.3")?;
//! let mut odometry = sextant::Odometry::new(&config)?;
//! for event in sextant::Capture::open("recording.pcap.zst")? {
//!     match event? {
//!         sextant::Event::Imu(sample) => odometry.push_imu(&sample)?,
//!         sextant::Event::Scan(scan) => odometry.push_scan(&scan)?,
//!     }
//!     for result in odometry.results() {
//!         println!("{} {:?}", result.pose.t_ns, result.pose.position);
//!     }
//! }
//! # Ok::<(), sextant::Error>(())
//! ```
mod capture;
mod config;
mod decoders;
mod error;
mod imu;
mod live;
mod odometry;
mod pcap;
mod recorder;
mod scan;
mod udp;

pub use capture::{run_capture, Capture, CaptureOptions, Event, Flow};
pub use config::{Config, LogLevel};
pub use decoders::{decode_recording_imu, DecoderStats, LivoxDecoder, VelodyneDecoder, VelodyneOptions};
pub use error::{Error, Result, Status};
pub use imu::ImuSource;
pub use live::{Live, LiveOptions, LiveOutput, LiveStats};
pub use odometry::{Odometry, OdometryCounters, OdometryResult, Pose};
pub use pcap::{Packet, PcapReader, Packets};
pub use recorder::{ipv4, Endpoint, Recorder};
pub use scan::{Point, Scan};
pub use udp::{Datagram, UdpReceiver};

/// An IMU sample (the C `sextant_imu_sample`): `t_ns`, `gyro` rad/s, `accel` m/s².
pub type ImuSample = sextant_sys::sextant_imu_sample;

/// UDP destination port of a recording's IMU datagrams.
pub const RECORDING_IMU_PORT: u16 = sextant_sys::SEXTANT_RECORDING_IMU_PORT as u16;

/// The runtime library's version, "MAJOR.MINOR.PATCH".
pub fn version() -> String {
    // SAFETY: static NUL-terminated storage.
    unsafe { std::ffi::CStr::from_ptr(sextant_sys::sextant_version()) }.to_string_lossy().into_owned()
}
