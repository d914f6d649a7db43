// The one bounded note list of CaptureSource and the live decoder: notes are kept in order up to
// the cap, then the last slot says that further notes were suppressed.
#include "pipeline/capture_notes.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sextant::drivers::pipeline {
namespace {

TEST(CaptureNotes, KeepsNotesInOrderBelowTheCap) {
  std::vector<std::string> notes;
  for (int i = 0; i < 5; ++i) AddCaptureNote(&notes, "note " + std::to_string(i));
  ASSERT_EQ(notes.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(notes[static_cast<std::size_t>(i)], "note " + std::to_string(i));
}

TEST(CaptureNotes, StopsAtTheCapWithASuppressedMarker) {
  std::vector<std::string> notes;
  for (std::size_t i = 0; i < 3 * kMaxCaptureNotes; ++i) AddCaptureNote(&notes, "note " + std::to_string(i));
  ASSERT_EQ(notes.size(), kMaxCaptureNotes);
  EXPECT_EQ(notes.front(), "note 0");
  EXPECT_EQ(notes[kMaxCaptureNotes - 2], "note " + std::to_string(kMaxCaptureNotes - 2));
  EXPECT_NE(notes.back().find("suppressed"), std::string::npos) << notes.back();
}

}  // namespace
}  // namespace sextant::drivers::pipeline
