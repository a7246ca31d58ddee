// Choosing a writer, and writing a result file atomically: into PATH.tmp, renamed over PATH
// only once the run has finished, so PATH never holds half a result.
#include "output/writers.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace singc {
namespace {

class FileWriter final : public ResultWriter {
 public:
  FileWriter(ResultFormat format, const QuadraticSystem& system, const RunInfo& info,
             const std::string& path)
      : path_(path), temporary_(path + ".tmp"), out_(temporary_, std::ios::binary) {
    if (!out_) throw std::runtime_error("cannot open '" + temporary_ + "' for writing");
    inner_ = make_stream_writer(format, system, info, out_);
  }
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  ~FileWriter() override {
    if (finished_) return;
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }

  void write_box(const Box& box, const BoxRecord& record) override {
    inner_->write_box(box, record);
  }
  void write_components(const std::vector<ComponentSummary>& components) override {
    inner_->write_components(components);
  }
  void write_topology(const Topology& topology) override { inner_->write_topology(topology); }

  void finish(const SolverStats& stats) override {
    inner_->finish(stats);
    out_.close();
    if (!out_) throw std::runtime_error("cannot write '" + temporary_ + "'");
    std::filesystem::rename(temporary_, path_);  // throws filesystem_error on failure
    finished_ = true;
  }

 private:
  std::string path_;
  std::string temporary_;
  std::ofstream out_;
  std::unique_ptr<ResultWriter> inner_;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<ResultWriter> make_stream_writer(ResultFormat format, const QuadraticSystem& system,
                                                 const RunInfo& info, std::ostream& out) {
  std::unique_ptr<ResultWriter> writer = format == ResultFormat::json
                                             ? detail::make_json_writer(system, info, out)
                                             : detail::make_csv_writer(system, info, out);
  if (info.components && !info.components_given)
    return detail::make_components_writer(std::move(writer), system, info);
  return writer;
}

std::unique_ptr<ResultWriter> make_file_writer(ResultFormat format, const QuadraticSystem& system,
                                               const RunInfo& info, const std::string& path) {
  return std::make_unique<FileWriter>(format, system, info, path);
}

}  // namespace singc
