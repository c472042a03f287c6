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
    // The columns' names, where the file named them (read_csv_with_header).
    std::vector<std::string> &
    names()
    {
      return names_;
    }
    // Whether the file has column `name`, and the column (which must exist).
    bool
    has(const std::string &name) const;
    const std::vector<double> &
    column(const std::string &name) const;

  private:
    std::vector<std::vector<double>> columns_;
    std::vector<std::string>         names_;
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

  // Reads `path` whose first line names its columns: each of `required`, any of `optional`,
  // in any order (a file without a header line has the required columns in their order).
  // Other names, or a name twice, are input errors of `parameter`, as are the problems
  // read_csv_table refuses.
  CsvTable
  read_csv_with_header(const std::string              &path,
                       const std::string              &folder,
                       const std::string              &parameter,
                       const std::vector<std::string> &required,
                       const std::vector<std::string> &optional);

  // The path as it will be opened: `path` itself if absolute or found in `folder`.
  std::string
  resolve_path(const std::string &path, const std::string &folder);
} // namespace graindamp
