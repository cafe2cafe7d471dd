#pragma once
// Wire images: what a reader gets from a message's text, computed from the message itself
// without writing or reading the text. An in-process port (the embedded match) hands these
// across instead of the text, so the agents and the server get exactly the values the text
// would have given them, bit for bit: the same match as over TCP. A message whose text the
// readers would read differently (a name that is no plain atom or that the reader takes for a
// keyword, a number that is not finite, an integer out of the readers' range) has no image
// here and goes as text, so its reading, or its error, stays the readers'.

#include <cstddef>
#include <vector>

#include "protocol/agent_effectors.h"
#include "protocol/agent_perceptors.h"

namespace scorpius::protocol {

// Replaces every field of `p` by what parsePercept(writePercept(p)) gives and returns true;
// false, with `p` unchanged, where that reading could differ from this function's.
bool toWireImage(Percept& p);

// The same for one effector message: every command becomes what
// parseEffectors(writeEffectors(commands)) gives. Only the commands an agent sends every cycle
// ((drive), (beam), (kick), (pantilt), (say), (catch), (syn)) have an image; false, with
// `commands` unchanged, for any other, for a bad argument, or when the text could be longer
// than `maxTextBytes` (the server refuses such a message as text).
bool toWireImage(std::vector<Effector>& commands, std::size_t maxTextBytes);

}  // namespace scorpius::protocol
