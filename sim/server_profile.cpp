// Server profiles from JSON (server_profile.h). Every key is optional (the struct default
// applies) but an unknown key or a wrong type is an error, so a typo cannot go unnoticed.

#include "sim/server_profile.h"

#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace scorpius::sim {
namespace {

using nlohmann::json;

class ProfileReader {
 public:
  explicit ProfileReader(std::string source) : source_(std::move(source)) {}

  // Reads obj[key] into out when present; records the first problem.
  template <typename T>
  void get(const json& obj, const std::string& path, const char* key, T& out) {
    seen_.insert(path + key);
    if (error_ || !obj.contains(key)) return;
    const json& v = obj.at(key);
    if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) return fail(path + key, "expected true or false");
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!v.is_string()) return fail(path + key, "expected a string");
    } else {
      if (!v.is_number()) return fail(path + key, "expected a number");
    }
    out = v.get<T>();
  }

  void checkKeys(const json& obj, const std::string& path) {
    for (auto it = obj.begin(); it != obj.end() && !error_; ++it) {
      if (it->is_object()) continue;
      if (!seen_.count(path + it.key())) fail(path + it.key(), "unknown key");
    }
  }
  void fail(const std::string& key, const std::string& what) {
    if (!error_) error_ = Error{source_ + ": " + key + ": " + what};
  }
  const std::optional<Error>& error() const { return error_; }

 private:
  std::string source_;
  std::set<std::string> seen_;
  std::optional<Error> error_;
};

const json& section(const json& root, const char* key) {
  static const json kEmpty = json::object();
  return root.contains(key) && root.at(key).is_object() ? root.at(key) : kEmpty;
}

void readKick(ProfileReader& r, const json& k, KickProfile& p) {
  const std::string s = "kick.";
  r.get(k, s, "margin_m", p.margin_m);
  r.get(k, s, "forcePerPower_N", p.forcePerPower_N);
  r.get(k, s, "torqueFactor", p.torqueFactor);
  r.get(k, s, "steps", p.steps);
  r.get(k, s, "minPower", p.minPower);
  r.get(k, s, "maxPower", p.maxPower);
  r.get(k, s, "powerSigma", p.powerSigma);
  r.get(k, s, "directionSigma_rad", p.directionSigma_rad);
  r.get(k, s, "minElevation_deg", p.minElevation_deg);
  r.get(k, s, "maxElevation_deg", p.maxElevation_deg);
  r.get(k, s, "elevationSigmaEnd_deg", p.elevationSigmaEnd_deg);
  r.get(k, s, "elevationSigmaMid_deg", p.elevationSigmaMid_deg);
  r.checkKeys(k, s);
}

void readDriveCatchPanTilt(ProfileReader& r, const json& root, ServerProfile& p) {
  const json& d = section(root, "drive");
  r.get(d, "drive.", "accelPerPower_mps2", p.drive.accelPerPower_mps2);
  r.get(d, "drive.", "damping_per_s", p.drive.damping_per_s);
  r.get(d, "drive.", "maxPower", p.drive.maxPower);
  r.get(d, "drive.", "sigma", p.drive.sigma);
  r.get(d, "drive.", "batteryPerPowerStep", p.drive.batteryPerPowerStep);
  r.get(d, "drive.", "maxHeightAboveRadius_m", p.drive.maxHeightAboveRadius_m);
  r.checkKeys(d, "drive.");
  const json& c = section(root, "catch");
  r.get(c, "catch.", "margin_m", p.catching.margin_m);
  r.get(c, "catch.", "areaDepth_m", p.catching.areaDepth_m);
  r.get(c, "catch.", "areaHalfWidth_m", p.catching.areaHalfWidth_m);
  r.checkKeys(c, "catch.");
  const json& t = section(root, "pantilt");
  r.get(t, "pantilt.", "maxDeltaPan_deg", p.panTilt.maxDeltaPan_deg);
  r.get(t, "pantilt.", "maxDeltaTilt_deg", p.panTilt.maxDeltaTilt_deg);
  r.get(t, "pantilt.", "sigma_deg", p.panTilt.sigma_deg);
  r.get(t, "pantilt.", "panMin_deg", p.panTilt.panMin_deg);
  r.get(t, "pantilt.", "panMax_deg", p.panTilt.panMax_deg);
  r.get(t, "pantilt.", "tiltMin_deg", p.panTilt.tiltMin_deg);
  r.get(t, "pantilt.", "tiltMax_deg", p.panTilt.tiltMax_deg);
  r.checkKeys(t, "pantilt.");
}

void readVision(ProfileReader& r, const json& v, VisionProfile& p) {
  const std::string s = "vision.";
  r.get(v, s, "intervalCycles", p.intervalCycles);
  r.get(v, s, "halfAngleH_deg", p.halfAngleH_deg);
  r.get(v, s, "halfAngleV_deg", p.halfAngleV_deg);
  r.get(v, s, "noise", p.noise);
  r.get(v, s, "distSigmaPercent", p.distSigmaPercent);
  r.get(v, s, "hSigma_deg", p.hSigma_deg);
  r.get(v, s, "vSigma_deg", p.vSigma_deg);
  r.get(v, s, "calibration_m", p.calibration_m);
  r.get(v, s, "minDistance_m", p.minDistance_m);
  r.get(v, s, "senseMyPos", p.senseMyPos);
  r.get(v, s, "seePlayers", p.seePlayers);
  r.checkKeys(v, s);
}

void readRest(ProfileReader& r, const json& root, ServerProfile& p) {
  r.get(root, "", "name", p.name);
  r.get(root, "", "description", p.description);
  r.get(root, "", "effectorRadius_m", p.effectorRadius_m);
  r.get(root, "", "agentStateIntervalCycles", p.agentStateIntervalCycles);
  r.get(root, "", "freezesRestingBodies", p.freezesRestingBodies);
  const json& h = section(root, "hear");
  r.get(h, "hear.", "range_m", p.hear.range_m);
  r.get(h, "hear.", "maxLength", p.hear.maxLength);
  r.get(h, "hear.", "capacityMax", p.hear.capacityMax);
  r.get(h, "hear.", "capacityInc", p.hear.capacityInc);
  r.get(h, "hear.", "capacityDecay", p.hear.capacityDecay);
  r.checkKeys(h, "hear.");
  const json& f = section(root, "referee");
  r.get(f, "referee.", "autoKickOff", p.referee.autoKickOff);
  r.get(f, "referee.", "kickOffWait_s", p.referee.kickOffWait_s);
  r.checkKeys(f, "referee.");
  const json& b = section(root, "body");
  r.get(b, "body.", "radius_m", p.body.radius_m);
  r.get(b, "body.", "mass_kg", p.body.mass_kg);
  r.get(b, "body.", "linearDrag_Nspm", p.body.linearDrag_Nspm);
  r.get(b, "body.", "angularDrag_Nmsprad", p.body.angularDrag_Nmsprad);
  r.get(b, "body.", "materialLeft", p.body.materialLeft);
  r.get(b, "body.", "materialRight", p.body.materialRight);
  r.get(b, "body.", "scene", p.body.scene);
  r.checkKeys(b, "body.");
}

}  // namespace

Result<ServerProfile> parseServerProfile(std::string_view text, std::string_view source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    return Error{std::string(source) + ": byte " + std::to_string(e.byte) + ": invalid JSON"};
  }
  if (!root.is_object()) return Error{std::string(source) + ": expected a JSON object"};
  ServerProfile p;
  ProfileReader r{std::string(source)};
  readRest(r, root, p);
  readKick(r, section(root, "kick"), p.kick);
  readDriveCatchPanTilt(r, root, p);
  readVision(r, section(root, "vision"), p.vision);
  r.checkKeys(root, "");
  for (auto it = root.begin(); it != root.end() && !r.error(); ++it) {
    static const std::set<std::string> kSections = {"kick",   "drive", "catch",   "pantilt",
                                                    "vision", "hear",  "referee", "body"};
    if (it->is_object() && !kSections.count(it.key())) r.fail(it.key(), "unknown section");
  }
  if (r.error()) return *r.error();
  return p;
}

Result<ServerProfile> loadServerProfile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the server profile"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseServerProfile(text.str(), path);
}

}  // namespace scorpius::sim
