# Part 2 of the team: phase-2 action selection on constructed world states, and whole teams
# playing seeded in-process matches against the embedded server (links sim/, which agent/
# itself never does).
scorpius_test(agent_team_tests
  SOURCES
    action_selection_test.cpp
    attack_play_test.cpp
    match_test.cpp
    trace_reuse_test.cpp
  DEPS agent sim)
