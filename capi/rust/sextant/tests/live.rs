//! The live handle from Rust: ports, the poll/stop/drain cycle, errors. (The trajectory through
//! a live run is checked from C in tests/e2e/capi_live.)
use sextant::{Config, Live, LiveOptions, LiveOutput, Status};

#[test]
fn a_live_run_binds_polls_stops_and_drains() {
    let options = LiveOptions {
        udp: vec!["127.0.0.1:0".into()],
        imu: vec!["udp:127.0.0.1:0".into()],
        sensor_model: "VLP-16".into(),
        ..LiveOptions::default()
    };
    assert_eq!(options.max_queued_scans, 4);
    let config = Config::new().unwrap();
    let mut live = Live::new(&options, &config).unwrap();
    assert_eq!(live.poll(0, |_| {}).unwrap_err().status, Status::Busy); // not started
    live.start().unwrap();
    assert_eq!(live.start().unwrap_err().status, Status::Busy);
    let (lidar, imu) = (live.port(0).unwrap(), live.port(1).unwrap());
    assert!(lidar != 0 && imu != 0 && lidar != imu);
    assert_eq!(live.port(2).unwrap_err().status, Status::InvalidArgument);
    assert_eq!(live.poll(0, |_| {}).unwrap_err().status, Status::Timeout);
    // A datagram that is no Velodyne packet: decoded as nothing, counted, no output.
    let sender = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
    sender.send_to(&[0u8; 10], ("127.0.0.1", lidar)).unwrap();
    live.stop().unwrap();
    let mut outputs = 0;
    let mut ended = false;
    for _ in 0..100 {
        match live.poll(100, |o| {
            if let LiveOutput::ScanPose { .. } = o {
                outputs += 1;
            }
        }) {
            Err(e) if e.status == Status::EndOfStream => {
                ended = true;
                break;
            }
            Err(e) => assert_eq!(e.status, Status::Timeout, "{e}"),
            Ok(_) => {}
        }
    }
    assert!(ended, "poll never ended after stop");
    assert_eq!(outputs, 0);
    let stats = live.stats().unwrap();
    assert_eq!((stats.scans, stats.scan_poses, stats.scans_dropped), (0, 0, 0));
}

#[test]
fn bad_options_are_named() {
    let config = Config::new().unwrap();
    let options = LiveOptions { udp: vec!["localhost:notaport".into()], ..LiveOptions::default() };
    let e = Live::new(&options, &config).err().unwrap();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("udp[0]"), "{e}");
    let mut nothing = Live::new(&LiveOptions::default(), &config).unwrap();
    assert_eq!(nothing.start().unwrap_err().status, Status::InvalidArgument);
}
