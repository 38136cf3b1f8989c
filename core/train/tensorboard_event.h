#pragma once
// TensorBoard Event protos encoded by hand with the field numbers of tensorflow/core/util/event.proto
// and summary.proto (no TensorFlow needed): scalars, text summaries and the session markers.

#include <cstdint>
#include <string>

namespace dojo::core {

/// Field numbers used (Event: wall_time 1 double, step 2 int64, file_version 3 string, summary 5,
/// session_log 6; Summary: value 1; Summary.Value: tag 1, simple_value 2 float, tensor 8, metadata 9;
/// SummaryMetadata: plugin_data 1; PluginData: plugin_name 1; TensorProto: dtype 1, tensor_shape 2,
/// string_val 8; SessionLog: status 1, START = 1).
namespace tb_fields {
inline constexpr int kEventWallTime = 1, kEventStep = 2, kEventFileVersion = 3, kEventSummary = 5, kEventSessionLog = 6;
inline constexpr int kSummaryValue = 1, kValueTag = 1, kValueSimpleValue = 2, kValueTensor = 8, kValueMetadata = 9;
inline constexpr int kMetadataPluginData = 1, kPluginName = 1;
inline constexpr int kTensorDtype = 1, kTensorShape = 2, kTensorStringVal = 8, kDtypeString = 7;
inline constexpr int kSessionLogStatus = 1, kSessionStart = 1;
}  // namespace tb_fields

/// The first event of every file: file_version "brain.Event:2".
std::string fileVersionEvent(double wallTime);
/// A scalar summary (simple_value) at `step`.
std::string scalarEvent(double wallTime, long long step, const std::string& tag, float value);
/// A text summary (a scalar DT_STRING tensor with the "text" plugin) at `step`.
std::string textEvent(double wallTime, long long step, const std::string& tag, const std::string& text);
/// SessionLog START at `step`: TensorBoard drops earlier files' events at or after this step (a resume).
std::string sessionStartEvent(double wallTime, long long step);

}  // namespace dojo::core
