// Progress lines: counts, agreement so far and an ETA; plain lines off a terminal (thinned out for big runs), one
// bar redrawn in place on a terminal.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "pipeline/progress.hpp"

namespace graspsim::pipeline {
namespace {

int count_of(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(Progress, PlainLinesCountTrialsAndAgreement) {
  std::ostringstream out;
  Progress progress(out, false, "validate");
  progress.start(4);
  progress.trial_done(true);
  progress.trial_done(false);
  progress.trial_done(std::nullopt);  // a physics failure: not compared
  progress.trial_done(true);
  progress.finish();
  const std::string text = out.str();
  EXPECT_EQ(count_of(text, "\n"), 4) << text;
  EXPECT_NE(text.find("graspsim: validate: 1/4 trials, agreement 1.00"), std::string::npos) << text;
  EXPECT_NE(text.find("graspsim: validate: 3/4 trials, agreement 0.50"), std::string::npos) << text;
  EXPECT_NE(text.find("4/4 trials, agreement 0.67, elapsed 0s, ETA 0s\n"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
}

TEST(Progress, BigRunsPrintEveryTwoPercentAndResumedRunsStartFromTheirCount) {
  std::ostringstream out;
  Progress progress(out, false, "run");
  progress.start(1000, 400, 300, 150);  // resumed: 400 done before, agreement 0.5 so far
  for (int i = 0; i < 600; ++i) progress.trial_done(true);
  const std::string text = out.str();
  EXPECT_NE(text.find("400/1000 trials, agreement 0.50"), std::string::npos) << text.substr(0, 200);
  EXPECT_LE(count_of(text, "\n"), 32);
  EXPECT_GE(count_of(text, "\n"), 25);
  EXPECT_NE(text.find("1000/1000 trials, agreement 0.83"), std::string::npos);
}

TEST(Progress, ATerminalGetsOneBarRedrawnInPlace) {
  std::ostringstream out;
  Progress progress(out, true, "run");
  progress.start(2);
  progress.trial_done(true);
  progress.trial_done(true);
  progress.finish();
  const std::string text = out.str();
  EXPECT_EQ(count_of(text, "\r"), 3);
  EXPECT_EQ(count_of(text, "\n"), 1);
  EXPECT_NE(text.find("[###############...............] 1/2 trials"), std::string::npos) << text;
  EXPECT_NE(text.find("[##############################] 2/2 trials"), std::string::npos) << text;
}

TEST(Progress, DurationsReadAsMinutesAndHours) {
  EXPECT_EQ(Progress::duration_text(45.4), "45s");
  EXPECT_EQ(Progress::duration_text(200), "3m20s");
  EXPECT_EQ(Progress::duration_text(3720), "1h02m");
  EXPECT_EQ(Progress::duration_text(-3), "0s");
}

}  // namespace
}  // namespace graspsim::pipeline
