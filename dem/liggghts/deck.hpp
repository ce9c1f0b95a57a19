// The LIGGGHTS input deck of a case: material, contact law, gravity, meshes, heap insertion,
// settling (or the restart of a settled heap) and the vibration with its dumps, written from
// the scenario and the case plan.
#pragma once
#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "dem/liggghts/case.hpp"
#include "dem/settings.hpp"

namespace vibcon::dem::liggghts {

// Everything up to the particles: box, material, contact law, step, gravity, meshes and the
// wall contact. Shared by the case deck and by decks of single-contact checks.
std::string deck_preamble(const Scenario& s, const DemSettings& d, const CasePlan& p,
                          const std::vector<std::string>& mesh_ids);

// The whole deck; the mesh files it loads, by LIGGGHTS mesh id (file meshes/<id>.stl). A fresh
// case pours and settles its heap and saves it (settled/heap.restart) before it vibrates; a case
// from_settled starts from the settled heap copied into start.restart.
std::string deck_text(const Scenario& s, const DemSettings& d, const CasePlan& p,
                      const std::vector<std::string>& mesh_ids, std::uint64_t seed, bool from_settled);

// The dump columns the deck writes and the reader expects, in order.
const std::vector<std::string>& dump_columns();

}  // namespace vibcon::dem::liggghts
