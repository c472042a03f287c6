#include "src/base/csv_table.h"

#include "src/base/errors.h"
#include "src/base/text.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace graindamp
{
  std::string
  resolve_path(const std::string &path, const std::string &folder)
  {
    const std::filesystem::path p(path);
    if (p.is_absolute() || folder.empty())
      return path;
    const std::filesystem::path in_folder = std::filesystem::path(folder) / p;
    return std::filesystem::exists(in_folder) ? in_folder.string() : path;
  }

  CsvTable
  read_csv_table(const std::string              &path,
                 const std::string              &folder,
                 const std::string              &parameter,
                 const std::vector<std::string> &names)
  {
    std::string header;
    for (const auto &n : names)
      header += (header.empty() ? "" : ",") + n;
    const std::string accepted = "a readable CSV file of finite numbers in columns " + header;
    const std::string file     = resolve_path(path, folder);
    std::ifstream     input(file);
    if (!input)
      throw InputError(parameter,
                       path,
                       accepted + " (no such file" +
                         (folder.empty() ? "" : " here or in " + folder) + ")");
    std::error_code error;
    if (std::filesystem::is_directory(file, error))
      throw InputError(parameter, path, accepted + " (this is a folder)");

    CsvTable table;
    auto    &columns = table.columns();
    columns.assign(names.size(), {});
    std::string line;
    int         line_number = 0;
    while (std::getline(input, line))
      {
        if (++line_number == 1)
          strip_byte_order_mark(line);
        if (trim(line).empty() || trim(line)[0] == '#')
          continue;
        const auto          fields = split(line, ',');
        std::vector<double> values(fields.size());
        bool                numeric = fields.size() == names.size();
        for (std::size_t k = 0; k < fields.size() && numeric; ++k)
          numeric = parse_double(fields[k], values[k]) && std::isfinite(values[k]);
        if (!numeric && line_number == 1 && fields.size() == names.size())
          {
            for (std::size_t k = 0; k < names.size(); ++k)
              if (fields[k] != names[k])
                throw InputError(parameter,
                                 path,
                                 accepted + " (line 1 names '" + excerpt(fields[k]) + "' where '" +
                                   names[k] + "' is expected)");
            continue;
          }
        if (!numeric)
          throw InputError(parameter,
                           path,
                           accepted + " (line " + std::to_string(line_number) + " is '" +
                             excerpt(trim(line)) + "')");
        for (std::size_t k = 0; k < names.size(); ++k)
          columns[k].push_back(values[k]);
      }
    if (table.rows() == 0)
      throw InputError(parameter, path, accepted + " (it has no data rows)");
    return table;
  }

  bool
  CsvTable::has(const std::string &name) const
  {
    return std::find(names_.begin(), names_.end(), name) != names_.end();
  }

  const std::vector<double> &
  CsvTable::column(const std::string &name) const
  {
    return columns_[static_cast<std::size_t>(std::find(names_.begin(), names_.end(), name) -
                                             names_.begin())];
  }

  namespace
  {
    // The first line of the file that is neither empty nor a comment ("" if none).
    std::string
    first_line(const std::string &file)
    {
      std::ifstream input(file);
      std::string   line;
      for (bool first = true; std::getline(input, line); first = false)
        {
          if (first)
            strip_byte_order_mark(line);
          if (!trim(line).empty() && trim(line)[0] != '#')
            return line;
        }
      return "";
    }

    std::string
    joined(const std::vector<std::string> &names)
    {
      std::string text;
      for (const auto &n : names)
        text += (text.empty() ? "" : ",") + n;
      return text;
    }
  } // namespace

  CsvTable
  read_csv_with_header(const std::string              &path,
                       const std::string              &folder,
                       const std::string              &parameter,
                       const std::vector<std::string> &required,
                       const std::vector<std::string> &optional)
  {
    // Without a header line (or a file that cannot be read, a folder, an empty file, which
    // read_csv_table refuses): the required columns.
    const std::string        line   = first_line(resolve_path(path, folder));
    const auto               fields = split(line, ',');
    double                   number = 0;
    const bool               header = !trim(line).empty() && !parse_double(fields[0], number);
    std::vector<std::string> names;
    for (const auto &field : fields)
      names.push_back(trim(field));
    if (!header)
      {
        CsvTable table = read_csv_table(path, folder, parameter, required);
        table.names()  = required;
        return table;
      }
    const std::string accepted =
      "a CSV file whose first line names its columns: " + joined(required) + ", and any of " +
      joined(optional);
    for (std::size_t k = 0; k < names.size(); ++k)
      {
        const bool known = std::count(required.begin(), required.end(), names[k]) +
                             std::count(optional.begin(), optional.end(), names[k]) >
                           0;
        if (!known || std::count(names.begin(), names.end(), names[k]) > 1)
          throw InputError(parameter,
                           path,
                           accepted + " (line 1 names '" + excerpt(names[k]) + "'" +
                             (known ? " twice)" : ")"));
      }
    for (const auto &name : required)
      if (std::count(names.begin(), names.end(), name) == 0)
        throw InputError(parameter, path, accepted + " (no column " + name + ")");
    CsvTable table = read_csv_table(path, folder, parameter, names);
    table.names()  = names;
    return table;
  }
} // namespace graindamp
