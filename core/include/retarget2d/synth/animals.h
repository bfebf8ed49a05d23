#pragma once
#include "retarget2d/synth/anatomy.h"

#include <string>
#include <utility>
#include <vector>

namespace retarget2d {

// The paper's cast: horse, camel, goat, deer (reference: horse) and panther (the black panther), cat,
// lion, wolf (reference: panther).
std::vector<std::string> animal_names();

// The paper's six (reference, target) pairs: horse to camel, goat, deer; panther to cat, lion, wolf.
std::vector<std::pair<std::string, std::string>> paper_pairs();

// The anatomy of `animal`, standing. Seed 0 is the canonical character; other seeds vary proportions
// within ranges wider than the cast (thick legs, giraffe necks, big heads, short tails) and pose it
// anywhere from standing to a full gallop. Throws InputError for an unknown animal.
Anatomy animal_anatomy(const std::string& animal, unsigned seed = 0);

} // namespace retarget2d
