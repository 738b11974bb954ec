#include "app/adit/progress_printer.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <thread>

using namespace adit;

TEST(ProgressLine, ShowsBarPercentCountsRateAndEta) {
  core::Progress::Snapshot s;
  s.fraction = 0.5;
  s.done = 50;
  s.total = 100;
  s.unit = "scans";
  s.message = "odometry";
  s.elapsed_s = 10;
  s.stage_elapsed_s = 10;
  s.eta_s = 10;
  const std::string line = cli::formatProgressLine(s, 10);
  EXPECT_EQ(line, "[#####.....]  50% odometry 50/100 scans 5.0/s elapsed 0:10 ETA 0:10");
}

TEST(ProgressLine, FinishedLineHasNoEta) {
  core::Progress::Snapshot s;
  s.fraction = 1;
  s.finished = true;
  s.elapsed_s = 3725;
  EXPECT_EQ(cli::formatProgressLine(s, 4), "[####] 100% elapsed 1:02:05");
}

TEST(ProgressPrinter, PlainOutputPrintsWholeLinesWithoutCarriageReturns) {
  core::Progress p;
  std::ostringstream out;
  {
    cli::ProgressPrinter printer(p, out, /*tty=*/false);
    p.begin("work", 10, "items");
    for (int i = 0; i < 10; ++i) {
      p.advance();
      std::this_thread::sleep_for(std::chrono::milliseconds(60));
    }
    p.finish();
  }
  const std::string s = out.str();
  EXPECT_EQ(s.find('\r'), std::string::npos);
  EXPECT_NE(s.find("100% work 10/10 items"), std::string::npos) << s;
  EXPECT_GE(std::count(s.begin(), s.end(), '\n'), 2);
}

TEST(ProgressPrinter, TtyOutputRedrawsInPlace) {
  core::Progress p;
  std::ostringstream out;
  {
    cli::ProgressPrinter printer(p, out, /*tty=*/true);
    p.begin("work", 4);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    p.finish();
  }
  const std::string s = out.str();
  EXPECT_NE(s.find("\r\033[K"), std::string::npos);
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1);
}
