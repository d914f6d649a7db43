//! The safe crate end to end: a real Velodyne capture from ../shared, odometry over a synthetic
//! recording (written by the ctest fixture, path in SEXTANT_TEST_RECORDING), callbacks, errors.
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use sextant::{run_capture, Capture, CaptureOptions, Config, Event, Flow, LogLevel, Odometry, Status};

/// ../shared beside the repository (or SEXTANT_SHARED_DIR). Missing: None outside CI (the test
/// says it skips), a failure under CI, like tests/support/shared_data.hpp.
fn shared(relative: &str) -> Option<PathBuf> {
    let root = std::env::var("SEXTANT_SHARED_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../../shared"));
    let path = root.join(relative);
    if path.exists() {
        return Some(path);
    }
    let ci = std::env::var("CI").map(|v| !v.is_empty()).unwrap_or(false);
    assert!(!ci, "CI is set but the shared test data is missing: {}", path.display());
    eprintln!("skipped: shared test data not found ({})", path.display());
    None
}

const VLP16: &str = "data/velodyne/vlp16_strongest_fw0x21_veloview_vlp-16-test-90deg-1-50-frames.pcap";

#[test]
fn real_capture_decodes_into_scans() {
    let path = match shared(VLP16) {
        Some(path) => path,
        None => return,
    };
    let mut scans = 0usize;
    let mut points = 0usize;
    let mut last_start = i64::MIN;
    for event in Capture::open(path.to_str().unwrap()).unwrap() {
        match event.unwrap() {
            Event::Scan(scan) => {
                assert!(scan.start_ns() >= last_start, "scans in time order");
                last_start = scan.start_ns();
                assert!(scan.end_ns() >= scan.start_ns());
                points += scan.points().len();
                scans += 1;
            }
            Event::Imu(_) => panic!("this capture has no IMU"),
        }
    }
    // The same file through the decoder directly gives the same totals.
    let mut reader = sextant::PcapReader::open(path.to_str().unwrap()).unwrap();
    let mut decoder = sextant::VelodyneDecoder::new(&Default::default()).unwrap();
    for packet in reader.packets() {
        let packet = packet.unwrap();
        if packet.destination.port == 2368 {
            decoder.feed(&packet.payload, packet.time_ns).unwrap();
        }
    }
    decoder.flush().unwrap();
    let direct: Vec<_> = decoder.scans().collect();
    assert!(scans > 5, "{scans} scans");
    assert_eq!(scans, direct.len());
    assert_eq!(points, direct.iter().map(|s| s.points().len()).sum::<usize>());
    assert_eq!(decoder.stats().scans as usize, scans);
}

#[test]
fn odometry_over_a_recording_follows_the_motion() {
    let recording = match std::env::var("SEXTANT_TEST_RECORDING") {
        Ok(path) => path,
        Err(_) => {
            eprintln!("skipped: SEXTANT_TEST_RECORDING not set (ctest's rust test writes it)");
            return;
        }
    };
    let mut config = Config::new().unwrap();
    config.set("filter_size_surf", "0.3").unwrap();
    config.set("filter_size_map", "0.3").unwrap();
    let messages = Arc::new(Mutex::new(Vec::<String>::new()));
    let sink = Arc::clone(&messages);
    config.set_log(LogLevel::Info, move |_, m| sink.lock().unwrap().push(m.to_owned())).unwrap();
    let mut odometry = Odometry::new(&config).unwrap();
    drop(config); // the engine keeps the closure alive
    let mut poses = Vec::new();
    let mut map_size = 0u64;
    for event in Capture::open(&recording).unwrap() {
        match event.unwrap() {
            Event::Imu(sample) => odometry.push_imu(&sample).unwrap(),
            Event::Scan(scan) => odometry.push_scan(&scan).unwrap(),
        }
        while let Some(r) = odometry.pop_result().unwrap() {
            map_size = r.map_points;
            poses.push((r.pose.t_ns, r.pose.position));
            // Health (issue #11): the reason text lives in the engine, the pointer is cleared.
            assert!(r.divergence_reason.is_null());
            assert_eq!(odometry.divergence_reason().is_empty(), r.diverged == 0);
            assert_eq!(r.voxel_leaf, 0.3);
        }
    }
    // The exported map holds what the last result was matched against (map_points: before the
    // last scan's insert) and that scan's points; finite, around the path.
    let map = odometry.map_points().unwrap();
    assert!(map.len() > 100, "{} map points", map.len());
    assert!(map_size > 0 && map.len() as u64 >= map_size, "{} >= {}", map.len(), map_size);
    assert!(map.iter().all(|p| p.iter().all(|c| c.is_finite() && c.abs() < 1000.0)));
    assert!(poses.len() >= 10, "{} poses", poses.len());
    assert!(poses.windows(2).all(|w| w[0].0 < w[1].0));
    // The synthetic path moves by metres within 3 s; a stuck estimate would stay near 0.
    let (_, last) = poses.last().unwrap();
    assert!(last[0].abs() + last[1].abs() > 0.05, "final position {last:?}");
    assert!(messages.lock().unwrap().iter().any(|m| m.contains("static initialization done")));
    let (initialized, reason) = odometry.initialized().unwrap();
    assert!(initialized, "{reason}");
    assert!(odometry.imu_pose().unwrap().t_ns >= poses.last().unwrap().0);
    let counters = odometry.counters().unwrap();
    assert_eq!(counters.scans as usize, poses.len());
    assert_eq!(counters.imu_ignored, 0); // appended counters are filled (not lidar_only)
}

#[test]
fn errors_carry_status_and_message() {
    let mut config = Config::new().unwrap();
    let e = config.set("no_such_key", "1").unwrap_err();
    assert_eq!(e.status, Status::NotFound);
    assert!(e.message.contains("no_such_key"), "{e}");
    assert_eq!(config.set("blind", "far").unwrap_err().status, Status::InvalidArgument);
    assert_eq!(config.set("bl\0ind", "1").unwrap_err().status, Status::InvalidArgument);
    assert_eq!(config.get("blind").unwrap(), "0.5");
    assert!(config.keys().unwrap().iter().any(|k| k == "filter_size_surf"));
    let e = sextant::PcapReader::open("/nonexistent/file.pcap").err().unwrap();
    assert!(e.message.contains("/nonexistent/file.pcap"), "{e}");
    let mut decoder = sextant::VelodyneDecoder::new(&Default::default()).unwrap();
    assert_eq!(decoder.feed(&[0u8; 10], 0).unwrap_err().status, Status::CorruptData);
    assert_eq!(decoder.stats().packets_rejected, 1);
    assert!(sextant::LivoxDecoder::new("mid99").is_err());
    assert!(sextant::decode_recording_imu(&[1, 2, 3]).is_err());
}

#[test]
fn a_panicking_log_closure_does_not_unwind_into_c() {
    let recording = match std::env::var("SEXTANT_TEST_RECORDING") {
        Ok(path) => path,
        Err(_) => return,
    };
    let mut config = Config::new().unwrap();
    let calls = Arc::new(Mutex::new(0));
    let counter = Arc::clone(&calls);
    config.set_log(LogLevel::Trace, move |_, _| {
        *counter.lock().unwrap() += 1;
        panic!("a closure that panics");
    }).unwrap();
    let mut odometry = Odometry::new(&config).unwrap();
    for event in Capture::open(&recording).unwrap().take(400) {
        if let Event::Imu(sample) = event.unwrap() {
            odometry.push_imu(&sample).unwrap();
        }
    }
    assert!(*calls.lock().unwrap() >= 1);
    assert!(odometry.initialized().unwrap().0);
}

#[test]
fn recorder_output_reads_back() {
    let dir = std::env::temp_dir().join(format!("sextant_rust_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("r.pcap.zst");
    let mut rec = sextant::Recorder::create(path.to_str().unwrap()).unwrap();
    rec.write_metadata(1, &[("site", "lab")]).unwrap();
    let sample = sextant::ImuSample { t_ns: 5, gyro: [0.0, 0.5, 0.0], accel: [0.0, 0.0, 9.8] };
    rec.write_imu(&sample, 0).unwrap();
    rec.write_packet(7, &sextant::ipv4(10, 0, 0, 1, 2368), &sextant::ipv4(10, 0, 0, 2, 2368), &[1, 2, 3]).unwrap();
    rec.close().unwrap();
    let mut reader = sextant::PcapReader::open(path.to_str().unwrap()).unwrap();
    let packets: Vec<_> = reader.packets().map(|p| p.unwrap()).collect();
    assert_eq!(packets.len(), 3);
    let (imu, stream) = sextant::decode_recording_imu(&packets[1].payload).unwrap();
    assert_eq!((imu.t_ns, imu.gyro[1], stream), (5, 0.5, 0));
    assert_eq!(packets[2].payload, vec![1, 2, 3]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn run_capture_calls_the_closure_per_result_and_can_stop() {
    let recording = match std::env::var("SEXTANT_TEST_RECORDING") {
        Ok(path) => path,
        Err(_) => return,
    };
    let mut config = Config::new().unwrap();
    config.set("filter_size_surf", "0.3").unwrap();
    config.set("filter_size_map", "0.3").unwrap();
    let mut seen = Vec::new();
    let counters = run_capture(&recording, &CaptureOptions::default(), &config, |r, points| {
        assert_eq!(points.len(), r.deskewed_count);
        // The health fields of issue #11 reach Rust (filter_size_surf 0.3, adaptive_voxel off).
        assert_eq!(r.voxel_leaf, 0.3);
        assert!(r.divergence_reason.is_null()); // cleared on the Rust side: it would dangle
        assert!(r.degenerate_position <= 3 && r.degenerate_rotation <= 3);
        assert!(r.position_eigenvalues[0] <= r.position_eigenvalues[2]);
        seen.push(r.pose.t_ns);
        Flow::Continue
    })
    .unwrap();
    assert!(seen.len() >= 10);
    assert_eq!(counters.scans as usize, seen.len());
    let mut calls = 0;
    run_capture(&recording, &CaptureOptions::default(), &config, |_, _| {
        calls += 1;
        if calls == 2 { Flow::Stop } else { Flow::Continue }
    })
    .unwrap();
    assert_eq!(calls, 2);
    let e = run_capture(&recording, &CaptureOptions::default(), &config, |_, _| panic!("closure panics")).unwrap_err();
    assert_eq!(e.status, Status::Internal);
    let capture = Capture::open(&recording).unwrap();
    assert!(capture.counters(false).unwrap().iter().any(|(name, _)| *name == "packets"));
    assert!(capture.settings().unwrap().is_empty()); // this synthetic recording has no metadata
    assert!(Capture::open_with("/nonexistent.pcap", &CaptureOptions::default()).is_err());
}

#[test]
fn udp_datagrams_reach_the_closure() {
    let mut receiver = sextant::UdpReceiver::open("127.0.0.1", 0).unwrap();
    let port = receiver.port().unwrap();
    assert_eq!(receiver.poll(0, |_| Flow::Continue).unwrap_err().status, Status::Timeout);
    let sender = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
    for i in 0..3u8 {
        sender.send_to(&[i, i, i], ("127.0.0.1", port)).unwrap();
    }
    let mut got = Vec::new();
    while got.len() < 3 {
        receiver.poll(2000, |d| {
            got.push((d.index, d.payload.to_vec()));
            Flow::Continue
        }).unwrap();
    }
    assert_eq!(got, vec![(0, vec![0, 0, 0]), (1, vec![1, 1, 1]), (2, vec![2, 2, 2])]);
    assert_eq!(sextant::UdpReceiver::open("127.0.0.1", port).err().unwrap().status, Status::Busy);
}
