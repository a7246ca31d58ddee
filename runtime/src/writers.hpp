// Private to the runtime: the concrete writers behind make_stream_writer().
#pragma once

#include <singc/result_writer.hpp>

namespace singc::detail {

std::unique_ptr<ResultWriter> make_csv_writer(const QuadraticSystem& system, const RunInfo& info,
                                              std::ostream& out);
std::unique_ptr<ResultWriter> make_json_writer(const QuadraticSystem& system, const RunInfo& info,
                                               std::ostream& out);

}  // namespace singc::detail
