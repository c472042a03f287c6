// Reading the numeric CSV files a scene may name (particle positions, force records).
#pragma once

#include <string>
#include <vector>

namespace graindamp
{
  class CsvTable
  {
  public:
    std::size_t
    rows() const
    {
      return columns_.empty() ? 0 : columns_[0].size();
    }
    const std::vector<double> &
    column(std::size_t k) const
    {
      return columns_[k];
    }
    std::vector<std::vector<double>> &
    columns()
    {
      return columns_;
    }

  private:
    std::vector<std::vector<double>> columns_;
  };

  // Reads `path` (relative paths are tried in `folder` first, then in the working
  // directory). The file has the given columns of finite numbers (NaN and infinities are
  // refused), optionally under a header line that names them. Problems are input errors of
  // `parameter`.
  CsvTable
  read_csv_table(const std::string              &path,
                 const std::string              &folder,
                 const std::string              &parameter,
                 const std::vector<std::string> &columns);

  // The path as it will be opened: `path` itself if absolute or found in `folder`.
  std::string
  resolve_path(const std::string &path, const std::string &folder);
} // namespace graindamp
