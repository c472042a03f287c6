#include "fem/reissner_mindlin_mitc.h"

#include "fem/deal_ii_tools.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/meshworker/mesh_loop.h>
#include <deal.II/numerics/data_out.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

namespace graindamp
{
  using namespace dealii;

  namespace
  {
    // The components of FE_Q(p)^3.
    constexpr unsigned int w_component = 0, theta_x_component = 1, theta_y_component = 2;
  } // namespace

  struct ReissnerMindlinMitc::DealIiObjects
  {
    explicit DealIiObjects(const int degree)
      : fe(FE_Q<2>(degree), 3)
      , dof_handler(triangulation)
    {}
    Triangulation<2>             triangulation;
    FESystem<2>                  fe;
    DoFHandler<2>                dof_handler;
    MappingQ1<2>                 mapping;
    SparsityPattern              sparsity;
    dealii::SparseMatrix<double> mass, stiffness;
  };

  namespace
  {
    // D, nu, kappa G h, rho h and the rotary inertia rho h^3 / 12; whether the shear sees
    // Pi theta (MITC) or theta.
    struct FormCoefficients
    {
      double D, nu, shear, rho_h, rotary;
      bool   mitc;
    };

    // weight[g][q] = L_g(t_q): the Lagrange polynomials on the p Gauss points of [0, 1] at
    // the p + 1 Gauss points, so that the projection P of a function f onto degree p - 1
    // is (P f)(t_q) = sum_g weight[g][q] f(s_g).
    std::vector<std::vector<double>>
    projection_weights(const unsigned int p)
    {
      const QGauss<1>                  tying(p), points(p + 1);
      std::vector<std::vector<double>> weight(p, std::vector<double>(p + 1, 1.0));
      for (unsigned int g = 0; g < p; ++g)
        for (unsigned int q = 0; q <= p; ++q)
          for (unsigned int m = 0; m < p; ++m)
            if (m != g)
              weight[g][q] *=
                (points.point(q)[0] - tying.point(m)[0]) / (tying.point(g)[0] - tying.point(m)[0]);
      return weight;
    }

    // The cell's Gauss points (p + 1 per direction), and the tying points of the shear's
    // x-part (p Gauss points in x, p + 1 in y) and y-part (p + 1 in x, p in y); points
    // numbered with x fastest, as deal.II's tensor-product quadratures are.
    struct ScratchData
    {
      ScratchData(const Mapping<2> &mapping, const FiniteElement<2> &fe, const unsigned int degree)
        : cell(mapping,
               fe,
               QGauss<2>(degree + 1),
               update_values | update_gradients | update_JxW_values)
        , tie_x(mapping, fe, Quadrature<2>(QGauss<1>(degree), QGauss<1>(degree + 1)), update_values)
        , tie_y(mapping, fe, Quadrature<2>(QGauss<1>(degree + 1), QGauss<1>(degree)), update_values)
        , weight(projection_weights(degree))
        , p(degree)
      {}
      ScratchData(const ScratchData &s)
        : ScratchData(s.cell.get_mapping(), s.cell.get_fe(), s.p)
      {}
      FEValues<2>                      cell, tie_x, tie_y;
      std::vector<std::vector<double>> weight;
      unsigned int                     p;
    };

    struct CopyData
    {
      FullMatrix<double>                   mass, stiffness;
      std::vector<types::global_dof_index> dof_indices;
    };

    // A shape function at a Gauss point: its component, value and gradient, and the
    // reduced rotation P_x theta_x (or P_y theta_y) that the shear strain sees.
    struct ShapeAtPoint
    {
      unsigned int component;
      double       value, dx, dy, reduced;
    };

    ShapeAtPoint
    shape_at(const ScratchData &s, const bool mitc, const unsigned int i, const unsigned int q)
    {
      const unsigned int p = s.p, qx = q % (p + 1), qy = q / (p + 1);
      const unsigned int c       = s.cell.get_fe().system_to_component_index(i).first;
      const Tensor<1, 2> grad    = s.cell.shape_grad(i, q);
      double             reduced = 0;
      for (unsigned int g = 0; g < p; ++g)
        if (c == theta_x_component)
          reduced += s.weight[g][qx] * s.tie_x.shape_value(i, g + p * qy);
        else if (c == theta_y_component)
          reduced += s.weight[g][qy] * s.tie_y.shape_value(i, qx + (p + 1) * g);
      const double value = s.cell.shape_value(i, q);
      return {c, value, grad[0], grad[1], mitc ? reduced : value};
    }

    // The energies' bilinear forms at a point for shape functions a and b (the header's).
    double
    stiffness_term(const FormCoefficients &k, const ShapeAtPoint &a, const ShapeAtPoint &b)
    {
      const auto curvatures = [](const ShapeAtPoint &s) {
        const double xx = s.component == theta_x_component ? s.dx : 0;
        const double yy = s.component == theta_y_component ? s.dy : 0;
        const double xy = s.component == theta_x_component ? s.dy :
                          s.component == theta_y_component ? s.dx :
                                                             0;
        return std::array<double, 3>{xx, yy, xy};
      };
      const auto shear_strain = [](const ShapeAtPoint &s) {
        if (s.component == w_component)
          return std::array<double, 2>{s.dx, s.dy};
        if (s.component == theta_x_component)
          return std::array<double, 2>{-s.reduced, 0};
        return std::array<double, 2>{0, -s.reduced};
      };
      const auto   ka = curvatures(a), kb = curvatures(b);
      const auto   ga = shear_strain(a), gb = shear_strain(b);
      const double bending = ka[0] * kb[0] + ka[1] * kb[1] +
                             k.nu * (ka[0] * kb[1] + ka[1] * kb[0]) +
                             0.5 * (1 - k.nu) * ka[2] * kb[2];
      return k.D * bending + k.shear * (ga[0] * gb[0] + ga[1] * gb[1]);
    }

    double
    mass_term(const FormCoefficients &k, const ShapeAtPoint &a, const ShapeAtPoint &b)
    {
      if (a.component != b.component)
        return 0;
      return (a.component == w_component ? k.rho_h : k.rotary) * a.value * b.value;
    }

    void
    assemble_cell(const FormCoefficients                             &k,
                  const typename DoFHandler<2>::active_cell_iterator &cell,
                  ScratchData                                        &scratch,
                  CopyData                                           &copy)
    {
      scratch.cell.reinit(cell);
      scratch.tie_x.reinit(cell);
      scratch.tie_y.reinit(cell);
      const unsigned int n = scratch.cell.dofs_per_cell;
      copy.mass.reinit(n, n);
      copy.stiffness.reinit(n, n);
      copy.dof_indices.resize(n);
      cell->get_dof_indices(copy.dof_indices);
      std::vector<ShapeAtPoint> shape(n);
      for (const unsigned int q : scratch.cell.quadrature_point_indices())
        {
          for (unsigned int i = 0; i < n; ++i)
            shape[i] = shape_at(scratch, k.mitc, i, q);
          const double dx = scratch.cell.JxW(q);
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              {
                copy.stiffness(i, j) += stiffness_term(k, shape[i], shape[j]) * dx;
                copy.mass(i, j) += mass_term(k, shape[i], shape[j]) * dx;
              }
        }
    }
  } // namespace

  ReissnerMindlinMitc::ReissnerMindlinMitc(const PlateDescription &plate,
                                           const C0ipResolution   &resolution)
    : PlateDiscretisation(plate, resolution)
  {
    const auto    start = std::chrono::steady_clock::now();
    DealIiObjects objects(resolution.degree);
    make_mesh(objects);
    assemble_system(objects);
    tabulate_cells(objects);
    finish_with_springs();
    assembly_time_s_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  std::string
  ReissnerMindlinMitc::description() const
  {
    std::ostringstream s;
    s << "Reissner-Mindlin " << (resolution_.mitc_shear ? "MITC" : "unreduced") << " FE_Q("
      << resolution_.degree << ")^3, " << resolution_.cells_x << " x " << resolution_.cells_y
      << " cells";
    return s.str();
  }

  // The uniform mesh and its dofs, numbered as deal.II distributes them (output_results
  // relies on the same numbering).
  void
  ReissnerMindlinMitc::make_mesh(DealIiObjects &o) const
  {
    make_plate_mesh(o.triangulation, plate_, resolution_.cells_x, resolution_.cells_y);
    o.dof_handler.distribute_dofs(o.fe);
  }

  void
  ReissnerMindlinMitc::assemble_system(DealIiObjects &o)
  {
    n_dofs_ = o.dof_handler.n_dofs();
    DynamicSparsityPattern pattern(n_dofs_);
    DoFTools::make_sparsity_pattern(o.dof_handler, pattern);
    o.sparsity.copy_from(pattern);
    o.mass.reinit(o.sparsity);
    o.stiffness.reinit(o.sparsity);
    const double              E = plate_.youngs_modulus_Pa, nu = plate_.poissons_ratio;
    const double              h = plate_.thickness_m, rho = plate_.density_kg_m3;
    const FormCoefficients    k{plate_.flexural_rigidity_N_m(),
                             nu,
                             shear_correction * E / (2 * (1 + nu)) * h,
                             rho * h,
                             rho * h * h * h / 12,
                             resolution_.mitc_shear};
    AffineConstraints<double> no_constraints;
    no_constraints.close();
    auto cell_worker = [&](const auto &cell, ScratchData &scratch, CopyData &copy) {
      assemble_cell(k, cell, scratch, copy);
    };
    auto copier = [&](const CopyData &copy) {
      no_constraints.distribute_local_to_global(copy.mass, copy.dof_indices, o.mass);
      no_constraints.distribute_local_to_global(copy.stiffness, copy.dof_indices, o.stiffness);
    };
    const ScratchData scratch(o.mapping, o.fe, resolution_.degree);
    MeshWorker::mesh_loop(o.dof_handler.begin_active(),
                          o.dof_handler.end(),
                          cell_worker,
                          copier,
                          scratch,
                          CopyData(),
                          MeshWorker::assemble_own_cells);
    mass_    = to_eigen(o.mass);
    bending_ = to_eigen(o.stiffness);
  }

  // w's dofs of each cell in lexicographic order, the heave (1 on w's dofs), the corner
  // vertices' w dofs and w's 1D support points.
  void
  ReissnerMindlinMitc::tabulate_cells(DealIiObjects &o)
  {
    const int                       p        = resolution_.degree;
    const int                       per_cell = dofs_per_cell();
    const std::vector<unsigned int> lexicographic =
      FETools::hierarchic_to_lexicographic_numbering<2>(p);
    cell_dofs_.assign(resolution_.cells_x * resolution_.cells_y * per_cell, -1);
    heave_ = Eigen::VectorXd::Zero(n_dofs_);
    std::vector<types::global_dof_index> local(o.fe.dofs_per_cell);
    for (const auto &cell : o.dof_handler.active_cell_iterators())
      {
        const int i = static_cast<int>(cell->center()[0] / cell_size_x());
        const int j = static_cast<int>(cell->center()[1] / cell_size_y());
        cell->get_dof_indices(local);
        int *dofs = cell_dofs_.data() + (j * resolution_.cells_x + i) * per_cell;
        for (unsigned int k = 0; k < o.fe.dofs_per_cell; ++k)
          {
            const auto [component_of, base_index] = o.fe.system_to_base_index(k);
            if (component_of.second != w_component)
              continue;
            dofs[lexicographic[base_index]] = static_cast<int>(local[k]);
            heave_[local[k]]                = 1;
          }
      }
    corner_dofs_       = corner_vertex_dofs(o.dof_handler, plate_); // w is the first component
    support_points_1d_ = lagrange_support_points_1d(o.fe.base_element(0), p);
  }

  namespace
  {
    // A field's components: w's name, and its rotations' (of a displacement w_m, in rad; of
    // a velocity v_m_s, in rad/s; else the field's name with theta_x and theta_y).
    std::vector<std::string>
    rotation_names(const std::string &name)
    {
      if (name == "w_m")
        return {name, "rotation_x_rad", "rotation_y_rad"};
      if (name == "v_m_s")
        return {name, "rotation_rate_x_rad_s", "rotation_rate_y_rad_s"};
      return {name, name + "_theta_x", name + "_theta_y"};
    }
  } // namespace

  void
  ReissnerMindlinMitc::output_results(
    const std::string                                                  &file,
    const std::vector<std::pair<std::string, const Eigen::VectorXd *>> &fields) const
  {
    DealIiObjects o(resolution_.degree);
    make_mesh(o);
    write_nodal_fields(o.dof_handler, fields, rotation_names, resolution_.degree, file);
  }

} // namespace graindamp
