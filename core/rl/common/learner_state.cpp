#include "core/rl/common/learner_state.h"

#include <algorithm>
#include <charconv>
#include <string>

namespace dojo::rl {

void writeStateHeader(core::BinaryWriter& out, std::string_view learner, std::uint32_t version) {
  out.writeString(std::string(learner) + "/" + std::to_string(version));
}

std::uint32_t readStateHeader(core::BinaryReader& in, std::string_view learner,
                              std::initializer_list<std::uint32_t> supported) {
  // A state without a header (a layout from before versioned tags) starts with a number, not a
  // short tag length.
  if (in.peek<std::uint64_t>() > 64)
    in.corrupt("not a " + std::string(learner) + " learner state, or one from before versioned state headers");
  // Split "<learner>/<version>"; a bare learner name is the unversioned layout 0.
  const std::string tag = in.readString();
  const std::size_t slash = tag.rfind('/');
  const std::string_view name = std::string_view(tag).substr(0, slash);
  std::uint32_t version = 0;
  if (slash != std::string::npos) {
    const char* first = tag.data() + slash + 1;
    const char* last = tag.data() + tag.size();
    const auto [end, error] = std::from_chars(first, last, version);
    if (error != std::errc() || end != last || first == last)
      in.corrupt("not a " + std::string(learner) + " learner state");
  }
  if (name != learner)
    in.corrupt("not a " + std::string(learner) + " learner state (found \"" + tag.substr(0, 40) + "\")");

  // Only the layouts this build knows.
  if (std::find(supported.begin(), supported.end(), version) == supported.end()) {
    std::string known;
    for (std::uint32_t v : supported) known += (known.empty() ? "" : ", ") + std::to_string(v);
    in.corrupt(std::string(learner) + " state version " + std::to_string(version) +
               " is not supported (this build reads " + known + ")");
  }
  return version;
}

}  // namespace dojo::rl
