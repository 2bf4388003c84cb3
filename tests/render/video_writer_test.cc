#include "sim/video_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/frame_recorder.h"
#include "tests/render/render_test_util.h"

namespace hmp::sim {
namespace {

// Runs a shell command and returns its stdout.
std::string Capture(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof(buffer), pipe.get())) out += buffer;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// ffprobe a stream field of the first video stream; -count_frames decodes every frame.
std::string Probe(const std::string& path, const std::string& field) {
  return Capture("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=" +
                 field + " -of default=noprint_wrappers=1:nokey=1 '" + path + "'");
}

TEST(FrameClockTest, FiveHundredHertzLoopRecordsThirtyFramesPerSecond) {
  FrameClock clock(30.0);
  int frames = 0;
  double t = 0.0;
  for (int step = 0; step < 1000; ++step) {  // 2 s of 2 ms steps, time accumulated like mj_step.
    frames += clock.Advance(t);
    t += 0.002;
  }
  EXPECT_EQ(frames, 60);
  EXPECT_EQ(clock.frames_taken(), 60);
  EXPECT_NEAR(clock.NextFrameTime(), 2.0, 1e-12);
}

TEST(FrameClockTest, CoarseStepsRepeatFramesToKeepVideoTime) {
  FrameClock clock(30.0);
  EXPECT_EQ(clock.Advance(0.0), 1);
  EXPECT_EQ(clock.Advance(0.0), 0);
  EXPECT_FALSE(clock.Due(0.03));
  EXPECT_TRUE(clock.Due(1.0 / 30.0));
  EXPECT_EQ(clock.Advance(0.1), 3);  // Frames at 1/30, 2/30, 3/30.
  EXPECT_THROW(FrameClock(0.0), std::invalid_argument);
}

TEST(VideoWriterTest, TwoSecondRunAtThirtyFpsDecodesToSixtyFrames) {
  testing::Model model = testing::LoadModelFromXmlString(testing::kRenderTestXml);
  testing::Data data(mj_makeData(model.get()));
  const std::string path = testing::OutputDir("video") + "/run.mp4";

  RecorderOptions options;
  options.video_path = path;
  options.fps = 30.0;
  options.render.width = 320;
  options.render.height = 240;
  FrameRecorder recorder(model.get(), options);
  mj_forward(model.get(), data.get());
  while (data->time < 2.0 - 1e-9) {  // The falling body gives frames that differ.
    recorder.Step(data.get());
    mj_step(model.get(), data.get());
  }
  recorder.Close();
  EXPECT_EQ(recorder.stats().frames_rendered, 60);
  EXPECT_EQ(recorder.stats().frames_recorded, 60);
  EXPECT_GT(recorder.stats().render_fps(), 0.0);
  EXPECT_EQ(recorder.last_frame().width, 320);

  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(Probe(path, "nb_read_frames"), "60");
  EXPECT_EQ(Probe(path, "width"), "320");
  EXPECT_EQ(Probe(path, "height"), "240");
  EXPECT_EQ(Probe(path, "pix_fmt"), "yuv420p");
  EXPECT_EQ(Probe(path, "codec_name"), "h264");
  EXPECT_EQ(Probe(path, "r_frame_rate"), "30/1");
}

TEST(VideoWriterTest, PngFramesFromTheRecorder) {
  testing::Model model = testing::LoadModelFromXmlString(testing::kRenderTestXml);
  testing::Data data(mj_makeData(model.get()));
  RecorderOptions options;
  options.png_dir = testing::OutputDir("png_frames");
  options.fps = 10.0;
  options.render.width = 160;
  options.render.height = 120;
  FrameRecorder recorder(model.get(), options);
  mj_forward(model.get(), data.get());
  while (data->time < 0.5 - 1e-9) {
    recorder.Step(data.get());
    mj_step(model.get(), data.get());
  }
  recorder.Close();
  EXPECT_EQ(recorder.stats().frames_recorded, 5);
  const Image last = ReadPng(options.png_dir + "/frame_00004.png");
  EXPECT_EQ(last.width, 160);
  EXPECT_EQ(last.height, 120);
}

TEST(VideoWriterTest, OddSizeIsRefused) {
  VideoOptions options;
  options.width = 641;
  try {
    VideoWriter writer(testing::OutputDir("odd") + "/odd.mp4", options);
    FAIL() << "expected VideoError";
  } catch (const VideoError& e) {
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
  }
}

TEST(VideoWriterTest, MissingFfmpegIsReported) {
  VideoOptions options;
  options.ffmpeg = "hmp_no_such_ffmpeg";
  try {
    VideoWriter writer(testing::OutputDir("missing") + "/x.mp4", options);
    FAIL() << "expected VideoError";
  } catch (const VideoError& e) {
    EXPECT_NE(std::string(e.what()).find("install ffmpeg"), std::string::npos) << e.what();
  }
}

TEST(VideoWriterTest, FailingFfmpegIsReportedWithItsMessage) {
  VideoOptions options;
  options.width = 64;
  options.height = 48;
  options.preset = "no_such_preset";  // x264 refuses it when the stream opens.
  const std::string path = testing::OutputDir("failing") + "/x.mp4";
  try {
    VideoWriter writer(path, options);
    for (int i = 0; i < 10; ++i) writer.Write(Image(64, 48));
    writer.Close();
    FAIL() << "expected VideoError";
  } catch (const VideoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("ffmpeg"), std::string::npos) << what;
  }
}

TEST(VideoWriterTest, WrongFrameSizeAndZeroFrames) {
  VideoOptions options;
  options.width = 64;
  options.height = 48;
  {
    VideoWriter writer(testing::OutputDir("wrong_size") + "/x.mp4", options);
    EXPECT_THROW(writer.Write(Image(32, 24)), VideoError);
    writer.Write(Image(64, 48));
    writer.Close();
    EXPECT_EQ(writer.frames_written(), 1);
  }
  VideoWriter empty(testing::OutputDir("empty") + "/x.mp4", options);
  EXPECT_THROW(empty.Close(), VideoError);
}

}  // namespace
}  // namespace hmp::sim
