#include "core/train/tensorboard_event.h"

#include <cstring>

namespace dojo::core {
namespace {
using namespace tb_fields;

// Protobuf wire format: varint keys (field << 3 | wire type) then the value.
void varint(std::string& out, std::uint64_t value) {
  while (value >= 0x80) {
    out.push_back(static_cast<char>((value & 0x7F) | 0x80));
    value >>= 7;
  }
  out.push_back(static_cast<char>(value));
}
void key(std::string& out, int field, int wireType) {
  varint(out, (static_cast<std::uint64_t>(field) << 3) | wireType);
}
void int64Field(std::string& out, int field, long long value) {
  key(out, field, 0);
  varint(out, static_cast<std::uint64_t>(value));
}
void bytesField(std::string& out, int field, const std::string& bytes) {
  key(out, field, 2);
  varint(out, bytes.size());
  out += bytes;
}
void doubleField(std::string& out, int field, double value) {
  key(out, field, 1);
  char raw[8];
  std::memcpy(raw, &value, 8);  // little-endian IEEE 754, as the wire format
  out.append(raw, 8);
}
void floatField(std::string& out, int field, float value) {
  key(out, field, 5);
  char raw[4];
  std::memcpy(raw, &value, 4);
  out.append(raw, 4);
}

// An Event with wall_time, step and one more (already encoded) field.
std::string event(double wallTime, long long step, int field, const std::string& payload) {
  std::string out;
  doubleField(out, kEventWallTime, wallTime);
  if (step != 0) int64Field(out, kEventStep, step);
  bytesField(out, field, payload);
  return out;
}

}  // namespace

std::string fileVersionEvent(double wallTime) { return event(wallTime, 0, kEventFileVersion, "brain.Event:2"); }

std::string scalarEvent(double wallTime, long long step, const std::string& tag, float value) {
  std::string v;
  bytesField(v, kValueTag, tag);
  floatField(v, kValueSimpleValue, value);
  std::string summary;
  bytesField(summary, kSummaryValue, v);
  return event(wallTime, step, kEventSummary, summary);
}

std::string textEvent(double wallTime, long long step, const std::string& tag, const std::string& text) {
  // A scalar string tensor (empty shape) and metadata naming the text plugin.
  std::string tensor, shape, plugin, metadata, v, summary;
  int64Field(tensor, kTensorDtype, kDtypeString);
  bytesField(tensor, kTensorShape, shape);
  bytesField(tensor, kTensorStringVal, text);
  bytesField(plugin, kPluginName, "text");
  bytesField(metadata, kMetadataPluginData, plugin);
  bytesField(v, kValueTag, tag);
  bytesField(v, kValueTensor, tensor);
  bytesField(v, kValueMetadata, metadata);
  bytesField(summary, kSummaryValue, v);
  return event(wallTime, step, kEventSummary, summary);
}

std::string sessionStartEvent(double wallTime, long long step) {
  std::string log;
  int64Field(log, kSessionLogStatus, kSessionStart);
  return event(wallTime, step, kEventSessionLog, log);
}

}  // namespace dojo::core
