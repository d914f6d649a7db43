# The `sextant` command line's contract: version, help, exit codes, errors on stderr.
# sextant_cli_test() is defined in tests/CMakeLists.txt.

sextant_cli_test(version EXIT 0 ARGS --version
                 STDOUT "^sextant ${PROJECT_VERSION}\n.*libpcap version.*zstd [0-9]")
sextant_cli_test(help EXIT 0 ARGS --help
                 STDOUT "record.*replay.*run.*info.*decode.*sim.*eval")
sextant_cli_test(no_command EXIT 2 ARGS STDERR "subcommand" STDOUT_EMPTY)
sextant_cli_test(unknown_command EXIT 2 ARGS frobnicate
                 STDERR "unknown command 'frobnicate'" STDOUT_EMPTY)
sextant_cli_test(unknown_option EXIT 2 ARGS --frobnicate STDERR "frobnicate" STDOUT_EMPTY)
sextant_cli_test(bad_log_level EXIT 2 ARGS --log-level loud info x.pcap STDERR "unknown log level 'loud'")
sextant_cli_test(missing_positional EXIT 2 ARGS info STDERR "capture is required" STDOUT_EMPTY)
foreach(command IN ITEMS record replay run info decode sim eval)
  sextant_cli_test(help_${command} EXIT 0 ARGS ${command} --help STDOUT "Usage: .*${command}")
endforeach()
# `sextant sim`'s usage errors (exit 2 naming the value) and its failure to write (exit 1).
sextant_cli_test(sim_unknown_scene EXIT 2 ARGS sim --scene moon -o x.pcap --ground-truth x.tum STDERR "moon")
sextant_cli_test(sim_unknown_sensor EXIT 2 ARGS sim --sensor kinect -o x.pcap --ground-truth x.tum STDERR "kinect")
sextant_cli_test(sim_rate_out_of_range EXIT 2 ARGS sim --rate 100 -o x.pcap --ground-truth x.tum STDERR "rate")
sextant_cli_test(sim_bad_extrinsic EXIT 2 ARGS sim --extrinsic 1,2 -o x.pcap --ground-truth x.tum
                 STDERR "--extrinsic '1,2': expected x,y,z")
sextant_cli_test(sim_missing_output EXIT 2 ARGS sim --ground-truth x.tum STDERR "output")
sextant_cli_test(sim_unwritable EXIT 1 ARGS sim --duration 0.2 -o /nonexistent/dir/x.pcap --ground-truth x.tum
                 STDERR "nonexistent")
# `sextant run --live`: sensor data on a recording record port is refused at start (exit 1).
sextant_cli_test(run_live_lidar_on_imu_record_port EXIT 1 ARGS run --live --udp 127.0.0.1:47800 --model VLP-16
                 STDERR "127.0.0.1:47800: port 47800 is the recording format's IMU record port")
sextant_cli_test(run_live_lidar_on_metadata_port EXIT 1 ARGS run --live --udp 127.0.0.1:47801 --model VLP-16
                 STDERR "port 47801 is the recording format's metadata record port")
