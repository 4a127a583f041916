#pragma once
/// The coupled wheelset–track model (track.model = "flexible") from a case: rail bases and
/// supports of both rails, rigid or flexible wheelset, contact geometry table of the case's
/// profiles, contact models, roughness per rail, output points. Modal bases come from the
/// modal cache when they were built before with the same inputs.
#include <memory>

#include "io/case_file.hpp"
#include "io/modal_cache.hpp"
#include "model/system/coupled_model.hpp"

namespace wtsim::io {

/// Railhead, web and foot points of paper Fig. 15 on the field side of the section outline of
/// the case, with their outward surface normals (section frame of the left rail).
std::vector<system::RailOutputPoint> rail_output_points(const CaseParameters& c);

std::unique_ptr<system::CoupledModel> build_coupled_model(const CaseParameters& c, const ModalCacheOptions& cache = {});

}  // namespace wtsim::io
