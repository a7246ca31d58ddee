// Private to the runtime: the concrete writers behind make_stream_writer().
#pragma once

#include <singc/result_writer.hpp>

namespace singc::detail {

std::unique_ptr<ResultWriter> make_csv_writer(const QuadraticSystem& system, const RunInfo& info,
                                              std::ostream& out);
std::unique_ptr<ResultWriter> make_json_writer(const QuadraticSystem& system, const RunInfo& info,
                                               std::ostream& out);

/// Holds every box until finish(), then writes each to `inner` with its connected component
/// (connected_components over the quantity columns, within component_tolerance(sigma)), then
/// the components.
std::unique_ptr<ResultWriter> make_components_writer(std::unique_ptr<ResultWriter> inner,
                                                     const QuadraticSystem& system,
                                                     const RunInfo& info);

}  // namespace singc::detail
