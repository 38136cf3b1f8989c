// trainer.tensorboard: the event file is read back with a decoder written here from the protobuf
// field numbers of TensorFlow's event.proto and summary.proto (TFRecord CRCs checked), and its
// returns, lengths, statistics and live edit compared with metrics.csv, train.csv and events.jsonl.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/base/input_error.h"
#include "core/train/session.h"
#include "core/train/tfrecord.h"
#include "tests/core/train/train_test_support.h"
#include "tests/support/test_catalog.h"

namespace dojo::core {
namespace {
using namespace testing;

// A minimal protobuf reader: the fields of one message as (number, wire type, raw value).
struct Field {
  int number = 0;
  int wire = 0;
  std::uint64_t varint = 0;
  std::string bytes;  // length-delimited payload, or the 4 / 8 raw bytes of fixed32 / fixed64
};

std::vector<Field> decode(const std::string& message) {
  std::vector<Field> fields;
  std::size_t at = 0;
  auto readVarint = [&] {
    std::uint64_t value = 0;
    for (int shift = 0; at < message.size(); shift += 7) {
      const auto byte = static_cast<unsigned char>(message[at++]);
      value |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
      if (!(byte & 0x80)) break;
    }
    return value;
  };
  while (at < message.size()) {
    Field f;
    const std::uint64_t key = readVarint();
    f.number = static_cast<int>(key >> 3);
    f.wire = static_cast<int>(key & 7);
    if (f.wire == 0) f.varint = readVarint();
    if (f.wire == 1 || f.wire == 5) {
      const std::size_t n = f.wire == 1 ? 8 : 4;
      f.bytes = message.substr(at, n);
      at += n;
    }
    if (f.wire == 2) {
      const auto n = static_cast<std::size_t>(readVarint());
      f.bytes = message.substr(at, n);
      at += n;
    }
    fields.push_back(f);
  }
  return fields;
}

// What one Event holds that the test looks at.
struct DecodedEvent {
  double wallTime = 0.0;
  long long step = 0;
  std::string fileVersion;
  bool sessionStart = false;
  std::vector<std::pair<std::string, float>> scalars;
  std::vector<std::pair<std::string, std::string>> texts;
};

DecodedEvent decodeEvent(const std::string& bytes) {
  DecodedEvent e;
  for (const Field& f : decode(bytes)) {
    if (f.number == 1 && f.wire == 1) std::memcpy(&e.wallTime, f.bytes.data(), 8);
    if (f.number == 2 && f.wire == 0) e.step = static_cast<long long>(f.varint);
    if (f.number == 3 && f.wire == 2) e.fileVersion = f.bytes;
    if (f.number == 6 && f.wire == 2)
      for (const Field& s : decode(f.bytes)) e.sessionStart |= s.number == 1 && s.varint == 1;
    if (f.number != 5 || f.wire != 2) continue;
    // Summary.value (1): tag (1), simple_value (2, float) or tensor (8) with string_val (8).
    for (const Field& v : decode(f.bytes)) {
      if (v.number != 1) continue;
      std::string tag, text;
      std::optional<float> simple;
      for (const Field& x : decode(v.bytes)) {
        if (x.number == 1) tag = x.bytes;
        if (x.number == 2 && x.wire == 5) {
          float value = 0.0f;
          std::memcpy(&value, x.bytes.data(), 4);
          simple = value;
        }
        if (x.number == 8)
          for (const Field& t : decode(x.bytes))
            if (t.number == 8) text = t.bytes;
      }
      if (simple)
        e.scalars.emplace_back(tag, *simple);
      else
        e.texts.emplace_back(tag, text);
    }
  }
  return e;
}

std::vector<std::filesystem::path> eventFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().filename().string().rfind("events.out.tfevents.", 0) == 0) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<DecodedEvent> readEvents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<DecodedEvent> events;
  for (const std::string& record : readTfRecords(bytes, file.string())) events.push_back(decodeEvent(record));
  return events;
}

// The values of one tag, with their steps, in file order.
std::vector<std::pair<long long, float>> series(const std::vector<DecodedEvent>& events, const std::string& tag) {
  std::vector<std::pair<long long, float>> out;
  for (const auto& e : events)
    for (const auto& [t, v] : e.scalars)
      if (t == tag) out.emplace_back(e.step, v);
  return out;
}

// One CSV column with the step column, skipping the header.
std::vector<std::pair<long long, double>> csvColumn(const std::filesystem::path& file, const std::string& column) {
  const auto lines = readLines(file);
  std::vector<std::string> header;
  std::stringstream h(lines.at(0));
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  const auto index = std::find(header.begin(), header.end(), column) - header.begin();
  std::vector<std::pair<long long, double>> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> cells;
    std::stringstream row(lines[i]);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    out.emplace_back(std::stoll(cells.at(0)), std::stod(cells.at(static_cast<std::size_t>(index))));
  }
  return out;
}

void expectSameSeries(const std::vector<std::pair<long long, float>>& logged,
                      const std::vector<std::pair<long long, double>>& csv, const std::string& what) {
  ASSERT_EQ(logged.size(), csv.size()) << what;
  ASSERT_FALSE(logged.empty()) << what;
  for (std::size_t i = 0; i < logged.size(); ++i) {
    EXPECT_EQ(logged[i].first, csv[i].first) << what << " row " << i;
    EXPECT_EQ(logged[i].second, static_cast<float>(csv[i].second)) << what << " row " << i;
  }
}

TEST(TfRecord, Crc32cOfTheStandardCheckString) {
  EXPECT_EQ(crc32c("123456789"), 0xE3069283u);  // RFC 3720's check value for CRC-32C
  const std::string record = tfRecord("hello");
  EXPECT_EQ(record.size(), 8u + 4u + 5u + 4u);
  EXPECT_EQ(readTfRecords(record, "x"), std::vector<std::string>{"hello"});
  std::string flipped = record;
  flipped[13] ^= 1;
  EXPECT_THROW(readTfRecords(flipped, "x"), InputError);
  EXPECT_THROW(readTfRecords(record.substr(0, record.size() - 2), "x"), InputError);
}

TEST(TensorBoardLog, MatchesTheCsvLogsAndHoldsTheLiveEdit) {
  ScratchDir dir;
  {
    Session session(testing::catalog(), configFromText(testing::catalog(), smallRunYaml(800, "  tensorboard: true\n")),
                    dir / "run");
    session.start(true);
    session.submit("algorithm", "learning_rate", "0.0005");
    session.resume();
    session.wait();
  }
  const auto files = eventFiles(dir / "run");
  ASSERT_EQ(files.size(), 1u);
  const auto events = readEvents(files[0]);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].fileVersion, "brain.Event:2");
  EXPECT_GT(events[0].wallTime, 1.5e9);

  // Every metrics.csv episode and train.csv statistic, in order, with its step.
  expectSameSeries(series(events, "rollout/ep_return"), csvColumn(dir / "run" / "metrics.csv", "return"), "return");
  expectSameSeries(series(events, "rollout/ep_length"), csvColumn(dir / "run" / "metrics.csv", "length"), "length");
  expectSameSeries(series(events, "reward/alive"), csvColumn(dir / "run" / "metrics.csv", "reward/alive"), "alive");
  expectSameSeries(series(events, "train/value_loss"), csvColumn(dir / "run" / "train.csv", "train/value_loss"),
                   "value_loss");
  expectSameSeries(series(events, "eval/mean_return"), csvColumn(dir / "run" / "eval.csv", "mean_return"), "eval");

  // The live edit as a text summary with the events.jsonl line.
  std::string edit;
  for (const auto& e : events)
    for (const auto& [tag, text] : e.texts)
      if (tag == "events/param") edit = text;
  EXPECT_NE(edit.find("\"key\":\"learning_rate\""), std::string::npos) << edit;
}

TEST(TensorBoardLog, ResumeStartsANewFileMarkedAtTheCheckpoint) {
  ScratchDir dir;
  {
    Session session(testing::catalog(), configFromText(testing::catalog(), smallRunYaml(800, "  tensorboard: true\n")),
                    dir / "run");
    session.start();
    session.wait();
  }
  auto resumed = Session::resumeRun(testing::catalog(), dir / "run", {{"trainer.steps", "1200", "--steps"}});
  resumed->start();
  resumed->wait();
  const auto files = eventFiles(dir / "run");
  ASSERT_EQ(files.size(), 2u);
  const auto second = readEvents(files[1]);
  ASSERT_GE(second.size(), 2u);
  EXPECT_EQ(second[0].fileVersion, "brain.Event:2");
  EXPECT_TRUE(second[1].sessionStart);
  EXPECT_EQ(second[1].step, 801);
  // Both files together hold as many returns as metrics.csv has rows.
  const auto first = readEvents(files[0]);
  EXPECT_EQ(series(first, "rollout/ep_return").size() + series(second, "rollout/ep_return").size(),
            csvColumn(dir / "run" / "metrics.csv", "return").size());
}

}  // namespace
}  // namespace dojo::core
