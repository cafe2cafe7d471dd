# agent/: the team. May use: soccer, protocol (and fuzzylite, nlohmann_json, Eigen).
# Explicit source list: add new agent sources here.
scorpius_library(agent
  SOURCES
    fuzzy/fuzzy_engine.cpp
    fuzzy/lookup_surface.cpp
    fuzzy/pass_type_engine.cpp
    fuzzy/positioning_engine.cpp
    fuzzy/strategy_engine.cpp
    strategy/ball_ownership.cpp
    strategy/formation.cpp
    strategy/positioning.cpp
    strategy/strategic_area.cpp
  PUBLIC_DEPS soccer protocol Eigen3::Eigen
  PRIVATE_DEPS fuzzylite::fuzzylite nlohmann_json::nlohmann_json)
# Part 1 (world model, skills, decision makers, connection):
target_sources(agent PRIVATE world/world_model.cpp world/world_estimator.cpp)
target_sources(agent PRIVATE world/localisation.cpp world/say_codec.cpp)
target_sources(agent PRIVATE decide/agent_params_json.cpp)
target_sources(agent PRIVATE decide/time_models.cpp decide/can_shoot_to_position.cpp)
target_sources(agent PRIVATE decide/shoot_to_goal.cpp decide/can_pass.cpp decide/can_dribble.cpp)
target_sources(agent PRIVATE decide/find_opponent_to_mark.cpp)
target_sources(agent PRIVATE skills/action.cpp skills/basic_skills.cpp skills/go_to.cpp)
target_sources(agent PRIVATE skills/kick_to_skill.cpp skills/intercept.cpp)
target_sources(agent PRIVATE skills/ball_skills.cpp skills/mark_skill.cpp)
target_sources(agent PRIVATE skills/find_ball_skill.cpp skills/say_skill.cpp)
target_sources(agent PRIVATE decide/phase1.cpp)
target_sources(agent PRIVATE connection/agent_connection.cpp)
# Part 2 (phase-2 action selection, set plays, goalie, the team runner):
target_sources(agent PRIVATE play/action_selection.cpp play/set_play.cpp play/goalie.cpp)
target_sources(agent PRIVATE play/play_assets.cpp play/player_brain.cpp)
target_sources(agent PRIVATE team/team_config.cpp team/team.cpp)
target_sources(agent PRIVATE play/attack_play.cpp)
