# The live pipeline's pieces (merge order, drop policy) and the pipeline on loopback sockets.
sextant_add_gtest(sextant_live_pipeline_test live_merge_test.cpp live_event_queue_test.cpp capture_notes_test.cpp
                  live_pipeline_loopback_test.cpp LIBS sextant::drivers sextant_test_warnings LABELS unit)
target_include_directories(sextant_live_pipeline_test PRIVATE ${PROJECT_SOURCE_DIR}/drivers)
