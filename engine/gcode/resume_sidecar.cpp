#include "engine/gcode/resume_sidecar.h"

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"

namespace engine {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "spiraldnc-resume/1";
const char* kMotion[] = {"G0", "G1", "G2", "G3"};
const char* kPlane[] = {"G17", "G18", "G19"};
const char* kDistance[] = {"G90", "G91"};
const char* kUnits[] = {"G70", "G71", "G700", "G710"};
const char* kFeedMode[] = {"G94", "G95"};
const char* kSpindle[] = {"M5", "M3", "M4"};

template <class E, std::size_t N>
E enum_from(const json& j, const char* key, const char* (&names)[N], const std::string& source) {
  const std::string value = j.at(key).get<std::string>();
  for (std::size_t i = 0; i < N; ++i) {
    if (value == names[i]) return static_cast<E>(i);
  }
  throw common::InputError(source + ": key '" + key + "' has the unknown value '" + value + "'");
}

json state_to_json(const ModalState& s) {
  return json{{"motion", kMotion[static_cast<int>(s.motion)]},
              {"plane", kPlane[static_cast<int>(s.plane)]},
              {"distance", kDistance[static_cast<int>(s.distance)]},
              {"units", kUnits[static_cast<int>(s.units)]},
              {"feed_mode", kFeedMode[static_cast<int>(s.feed_mode)]},
              {"work_offset", s.work_offset},
              {"feed", s.feed},
              {"spindle_rpm", s.spindle_rpm},
              {"spindle", kSpindle[static_cast<int>(s.spindle)]},
              {"tool", s.tool},
              {"offset", s.offset},
              {"coolant", s.coolant},
              {"position_tip_mm", {s.position_tip_mm.x, s.position_tip_mm.y, s.position_tip_mm.z}},
              {"last_block_number", s.last_block_number},
              {"program_ended", s.program_ended}};
}

ModalState state_from_json(const json& j, const std::string& source) {
  ModalState s;
  s.motion = enum_from<MotionMode>(j, "motion", kMotion, source);
  s.plane = enum_from<Plane>(j, "plane", kPlane, source);
  s.distance = enum_from<DistanceMode>(j, "distance", kDistance, source);
  s.units = enum_from<UnitsMode>(j, "units", kUnits, source);
  s.feed_mode = enum_from<FeedMode>(j, "feed_mode", kFeedMode, source);
  s.spindle = enum_from<SpindleState>(j, "spindle", kSpindle, source);
  s.work_offset = j.at("work_offset").get<int>();
  s.feed = j.at("feed").get<double>();
  s.spindle_rpm = j.at("spindle_rpm").get<double>();
  s.tool = j.at("tool").get<long>();
  s.offset = j.at("offset").get<long>();
  s.coolant = j.at("coolant").get<bool>();
  const json& p = j.at("position_tip_mm");
  if (!p.is_array() || p.size() != 3) throw common::InputError(source + ": position_tip_mm must be [x, y, z]");
  s.position_tip_mm = {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
  s.last_block_number = j.at("last_block_number").get<long>();
  s.program_ended = j.at("program_ended").get<bool>();
  return s;
}

// Runs `body`, turning nlohmann errors (missing key, wrong type, bad JSON) into one InputError line.
template <class F>
auto guarded(const std::string& source, F body) {
  try {
    return body();
  } catch (const json::exception& e) {
    throw common::InputError(source + ": " + e.what());
  }
}

}  // namespace

std::filesystem::path resume_sidecar_path(const std::filesystem::path& program) {
  std::filesystem::path p = program;
  p += ".resume.json";
  return p;
}

std::string modal_state_json(const ModalState& state) { return state_to_json(state).dump(); }

ModalState parse_modal_state_json(const std::string& json_text, const std::string& source) {
  return guarded(source, [&] { return state_from_json(json::parse(json_text), source); });
}

std::string resume_sidecar_json(const ResumeSidecar& sidecar) {
  json points = json::array();
  for (const auto& rp : sidecar.resume_points) {
    points.push_back({{"index", rp.resume_index},
                      {"block_number", rp.block_number},
                      {"line", rp.line},
                      {"byte_offset", rp.byte_offset},
                      {"state", state_to_json(rp.state_before)}});
  }
  json j{{"format", kFormat},
         {"program", sidecar.program},
         {"program_bytes", sidecar.program_bytes},
         {"resume_points", points}};
  return j.dump(1) + "\n";
}

ResumeSidecar parse_resume_sidecar(const std::string& json_text, const std::string& source) {
  return guarded(source, [&] {
    const json j = json::parse(json_text);
    if (j.at("format").get<std::string>() != kFormat) {
      throw common::InputError(source + ": format is not " + std::string(kFormat));
    }
    ResumeSidecar s;
    s.program = j.at("program").get<std::string>();
    s.program_bytes = j.at("program_bytes").get<std::size_t>();
    for (const json& p : j.at("resume_points")) {
      WrittenResumePoint rp;
      rp.resume_index = p.at("index").get<long>();
      rp.block_number = p.at("block_number").get<long>();
      rp.line = p.at("line").get<std::size_t>();
      rp.byte_offset = p.at("byte_offset").get<std::size_t>();
      rp.state_before = state_from_json(p.at("state"), source);
      s.resume_points.push_back(rp);
    }
    return s;
  });
}

void write_resume_sidecar(const std::filesystem::path& path, const ResumeSidecar& sidecar) {
  common::write_file_atomically(path, resume_sidecar_json(sidecar));
}

ResumeSidecar read_resume_sidecar(const std::filesystem::path& path) {
  return parse_resume_sidecar(common::read_file(path), path.string());
}

}  // namespace engine
