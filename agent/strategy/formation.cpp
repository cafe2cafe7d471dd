#include "agent/strategy/formation.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "agent/strategy/team_strategy.h"

namespace scorpius::agent {

namespace {

using Json = nlohmann::json;

// The tolerance for "home is the centre of the area": authoring precision, 1 cm.
constexpr double kHomeTolerance_m = 0.01;

struct Reader {
  const std::string& source;
  const FieldGeometry& field;

  [[nodiscard]] Error fail(const std::string& key, const std::string& what) const {
    return Error{source + ": " + key + ": " + what};
  }

  Status member(const Json& obj, const std::string& objKey, const char* name, Json::value_t type,
                const Json*& out) const {
    const std::string key = objKey.empty() ? name : objKey + "." + name;
    if (!obj.contains(name)) return fail(key, "missing");
    const Json& v = obj.at(name);
    const bool numberOk = type == Json::value_t::number_float && v.is_number();
    if (v.type() != type && !numberOk) return fail(key, std::string("expected ") + typeName(type));
    out = &v;
    return Ok{};
  }

  static const char* typeName(Json::value_t t) {
    switch (t) {
      case Json::value_t::object:
        return "an object";
      case Json::value_t::array:
        return "an array";
      case Json::value_t::string:
        return "a string";
      default:
        return "a number";
    }
  }

  Status number(const Json& obj, const std::string& objKey, const char* name, double& out) const {
    const Json* v = nullptr;
    if (Status s = member(obj, objKey, name, Json::value_t::number_float, v); !s) return s;
    out = v->get<double>();
    if (!std::isfinite(out)) return fail(objKey + "." + name, "expected a finite number");
    return Ok{};
  }

  Status point(const Json& obj, const std::string& objKey, const char* name,
               Eigen::Vector2d& out) const {
    const std::string key = objKey + "." + name;
    if (!obj.contains(name)) return fail(key, "missing");
    const Json& v = obj.at(name);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      return fail(key, "expected [x, y] numbers");
    }
    out = {v[0].get<double>(), v[1].get<double>()};
    if (!out.allFinite()) return fail(key, "expected finite numbers");
    const bool inside = std::abs(out.x()) <= field.halfLength() + 1e-9 &&
                        std::abs(out.y()) <= field.halfWidth() + 1e-9;
    if (!inside)
      return fail(key, "outside the " + std::to_string(field.length_m) + " x " +
                           std::to_string(field.width_m) + " m field");
    return Ok{};
  }
};

Status readRoles(const Reader& r, const Json& doc, Formation& f) {
  const Json* roles = nullptr;
  if (Status s = r.member(doc, "", "roles", Json::value_t::object, roles); !s) return s;
  for (std::size_t i = 0; i < kRoleNames.size(); ++i) {
    const std::string name(kRoleNames[i]);
    const Json* role = nullptr;
    if (Status s = r.member(*roles, "roles", name.c_str(), Json::value_t::object, role); !s) {
      return s;
    }
    const std::string roleKey = "roles." + name;
    const Json* shifts = nullptr;
    if (Status s = r.member(*role, roleKey, "strategyShiftX_m", Json::value_t::object, shifts);
        !s) {
      return s;
    }
    for (std::size_t k = 0; k < kStrategyNames.size(); ++k) {
      const std::string strategy(kStrategyNames[k]);
      double& shift = f.roles[i].strategyShiftX_m[k];
      if (Status s = r.number(*shifts, roleKey + ".strategyShiftX_m", strategy.c_str(), shift);
          !s) {
        return s;
      }
      if (std::abs(shift) > r.field.length_m) {
        return r.fail(roleKey + ".strategyShiftX_m." + strategy, "larger than the field");
      }
    }
    double& follow = f.roles[i].ballFollowY;
    if (Status s = r.number(*role, roleKey, "ballFollowY", follow); !s) return s;
    if (follow < 0.0 || follow > 1.0) return r.fail(roleKey + ".ballFollowY", "must be in [0, 1]");
  }
  return Ok{};
}

Status readSlot(const Reader& r, const Json& p, const std::string& key, FormationSlot& slot) {
  if (!p.is_object()) return r.fail(key, "expected an object");
  const Json* unum = nullptr;
  if (Status s = r.member(p, key, "unum", Json::value_t::number_unsigned, unum); !s) {
    return r.fail(key + ".unum", "expected an integer 1..11");
  }
  const auto u = unum->get<std::uint64_t>();
  if (u < 1 || u > 11) return r.fail(key + ".unum", "expected an integer 1..11");
  slot.unum = static_cast<std::uint8_t>(u);
  const Json* role = nullptr;
  if (Status s = r.member(p, key, "role", Json::value_t::string, role); !s) return s;
  const std::optional<Role> parsed = parseRole(role->get<std::string>());
  if (!parsed) {
    return r.fail(key + ".role", "unknown role '" + role->get<std::string>() +
                                     "' (goalie, defender, halfback, attacker)");
  }
  slot.role = *parsed;
  const Json* area = nullptr;
  if (Status s = r.member(p, key, "area", Json::value_t::object, area); !s) return s;
  if (Status s = r.point(*area, key + ".area", "min", slot.area.min_m); !s) return s;
  if (Status s = r.point(*area, key + ".area", "max", slot.area.max_m); !s) return s;
  if ((slot.area.size().array() <= 0.0).any()) {
    return r.fail(key + ".area", "min must be below max in x and y");
  }
  if (Status s = r.point(p, key, "home", slot.home_m); !s) return s;
  const Eigen::Vector2d c = slot.area.centre();
  if ((slot.home_m - c).norm() > kHomeTolerance_m) {
    std::ostringstream what;
    what << "must be the centre of the area (" << c.x() << ", " << c.y() << ")";
    return r.fail(key + ".home", what.str());
  }
  return Ok{};
}

Status readPlayers(const Reader& r, const Json& doc, Formation& f) {
  const Json* players = nullptr;
  if (Status s = r.member(doc, "", "players", Json::value_t::array, players); !s) return s;
  if (players->size() != 11) {
    return r.fail("players", "expected 11 players, found " + std::to_string(players->size()));
  }
  std::array<bool, 11> seen{};
  for (std::size_t i = 0; i < players->size(); ++i) {
    const std::string key = "players[" + std::to_string(i) + "]";
    FormationSlot slot;
    if (Status s = readSlot(r, (*players)[i], key, slot); !s) return s;
    if (seen[slot.unum - 1]) {
      return r.fail(key + ".unum", "uniform number " + std::to_string(slot.unum) + " twice");
    }
    seen[slot.unum - 1] = true;
    // rcssserver3d treats uniform number 1 as the goal keeper (it may catch).
    if ((slot.unum == 1) != (slot.role == Role::Goalie)) {
      return r.fail(key + ".role", "uniform number 1, and only 1, must be the goalie");
    }
    f.players[slot.unum - 1] = slot;
  }
  return Ok{};
}

}  // namespace

Result<Formation> parseFormation(std::string_view json, const std::string& sourceName,
                                 const FieldGeometry& field) {
  Json doc;
  try {
    doc = Json::parse(json.begin(), json.end());
  } catch (const Json::parse_error& e) {
    // nlohmann's message already says "at line L, column C".
    return Error{sourceName + ": " + e.what()};
  }
  const Reader r{sourceName, field};
  if (!doc.is_object()) return r.fail("(top level)", "expected an object");
  Formation f;
  const Json* name = nullptr;
  if (Status s = r.member(doc, "", "name", Json::value_t::string, name); !s) return s.error();
  f.name = name->get<std::string>();
  if (f.name.empty()) return r.fail("name", "must not be empty");
  if (Status s = readRoles(r, doc, f); !s) return s.error();
  if (Status s = readPlayers(r, doc, f); !s) return s.error();
  return f;
}

Result<Formation> loadFormation(const std::string& path, const FieldGeometry& field) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open file"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseFormation(text.str(), path, field);
}

}  // namespace scorpius::agent
