#include "src/io/vtk_series.h"

#include "src/io/vtk_files.h"
#include "src/plate/plate_registry.h"

#include <cstdio>
#include <filesystem>

namespace graindamp
{
  namespace
  {
    std::string
    frame_name(const std::string &kind, const long frame, const std::string &extension)
    {
      char name[64];
      std::snprintf(name, sizeof name, "%s-%06ld%s", kind.c_str(), frame, extension.c_str());
      return name;
    }
  } // namespace

  VtkSeries::VtkSeries(const std::string       &folder,
                       const long               stride,
                       const double             dt,
                       const PlateDescription  &plate,
                       const ContainerGeometry &container,
                       const bool               has_particles)
    : folder_(folder)
    , stride_(stride)
    , dt_(dt)
    , plate_(plate)
    , has_particles_(has_particles)
    , has_container_(container.present)
  {
    std::filesystem::create_directories(folder_);
    if (has_container_)
      {
        write_vtp_container(folder_ + "/container.vtp", container, 0.5 * plate.thickness_m);
        write_pvd(folder_ + "/container.pvd", {{0.0, "container.vtp"}});
      }
  }

  namespace
  {
    // The surface read at the nodes of its backend's picture grid, as a rectilinear grid.
    std::string
    write_sampled_surface(const std::string      &stem,
                          const PlateModel       &plate,
                          const PlateDescription &description)
    {
      const auto [x, y] = tools_of(plate).picture_grid(plate, description);
      std::vector<SurfacePoint> points;
      for (const double yj : y)
        for (const double xi : x)
          points.push_back({xi, yj});
      std::vector<SurfaceState> states;
      plate.surface_at(points, states);
      std::vector<double> w(points.size()), v(points.size());
      for (std::size_t k = 0; k < points.size(); ++k)
        {
          w[k] = states[k].height_m - 0.5 * description.thickness_m;
          v[k] = states[k].velocity_m_s;
        }
      write_vtr_grid(stem + ".vtr", x, y, {{"w_m", w}, {"v_m_s", v}});
      return ".vtr";
    }
  } // namespace

  void
  VtkSeries::write_frame(const long step, const PlateModel &plate, const ParticleArrays *particles)
  {
    const long        frame = step / stride_;
    const std::string stem  = folder_ + "/" + frame_name("plate", frame, "");
    const PlateTools &tools = tools_of(plate);
    plate_extension_        = tools.write_surface_picture ?
                                tools.write_surface_picture(plate, stem, plate_) :
                                std::string();
    if (plate_extension_.empty())
      plate_extension_ = write_sampled_surface(stem, plate, plate_);
    if (has_particles_ && particles)
      write_vtp_particles(folder_ + "/" + frame_name("particles", frame, ".vtp"), *particles);
    write_collections(frame);
  }

  // Every frame up to `last_frame`: those of a run continued from a checkpoint were written
  // before it stopped.
  void
  VtkSeries::write_collections(const long last_frame) const
  {
    std::vector<std::pair<double, std::string>> plate, particles;
    for (long k = 0; k <= last_frame; ++k)
      {
        const double t = static_cast<double>(k * stride_) * dt_;
        plate.emplace_back(t, frame_name("plate", k, plate_extension_));
        particles.emplace_back(t, frame_name("particles", k, ".vtp"));
      }
    write_pvd(folder_ + "/plate.pvd", plate);
    if (has_particles_)
      write_pvd(folder_ + "/particles.pvd", particles);
  }
} // namespace graindamp
