#include "fem/kirchhoff_love_c0ip.h"

#include "fem/deal_ii_tools.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_interface_values.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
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

  struct KirchhoffLoveC0ip::DealIiObjects
  {
    explicit DealIiObjects(const int degree)
      : fe(degree)
      , dof_handler(triangulation)
    {}
    Triangulation<2>             triangulation;
    FE_Q<2>                      fe;
    DoFHandler<2>                dof_handler;
    MappingQ1<2>                 mapping;
    SparsityPattern              sparsity;
    dealii::SparseMatrix<double> mass, bending;
  };

  namespace
  {
    // What a cell or face worker needs, copied once per thread by mesh_loop.
    struct ScratchData
    {
      ScratchData(const Mapping<2> &mapping, const FiniteElement<2> &fe, const unsigned int points)
        : fe_values(mapping,
                    fe,
                    QGauss<2>(points),
                    update_values | update_hessians | update_JxW_values)
        , fe_interface_values(mapping,
                              fe,
                              QGauss<1>(points),
                              update_gradients | update_hessians | update_normal_vectors |
                                update_JxW_values)
      {}
      ScratchData(const ScratchData &s)
        : fe_values(s.fe_values.get_mapping(),
                    s.fe_values.get_fe(),
                    s.fe_values.get_quadrature(),
                    s.fe_values.get_update_flags())
        , fe_interface_values(s.fe_interface_values.get_mapping(),
                              s.fe_interface_values.get_fe(),
                              s.fe_interface_values.get_quadrature(),
                              s.fe_interface_values.get_update_flags())
      {}
      FEValues<2>          fe_values;
      FEInterfaceValues<2> fe_interface_values;
    };

    struct FaceCopyData
    {
      FullMatrix<double>                   stiffness;
      std::vector<types::global_dof_index> joint_dof_indices;
    };

    struct CopyData
    {
      FullMatrix<double>                   mass, stiffness;
      std::vector<types::global_dof_index> dof_indices;
      std::vector<FaceCopyData>            faces;
    };
  } // namespace

  KirchhoffLoveC0ip::KirchhoffLoveC0ip(const PlateDescription &plate,
                                       const C0ipResolution   &resolution)
    : PlateDiscretisation(plate, resolution)
  {
    const auto    start = std::chrono::steady_clock::now();
    DealIiObjects objects(resolution.degree);
    setup_system(objects);
    assemble_system(objects);
    corner_dofs_ = corner_vertex_dofs(objects.dof_handler, plate_);
    tabulate_cells(objects);
    heave_ = Eigen::VectorXd::Ones(n_dofs_); // w alone: every dof a displacement
    finish_with_springs();
    assembly_time_s_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  std::string
  KirchhoffLoveC0ip::description() const
  {
    std::ostringstream s;
    s << "C0IP FE_Q(" << resolution_.degree << "), " << resolution_.cells_x << " x "
      << resolution_.cells_y << " cells, penalty factor " << resolution_.penalty_factor;
    return s.str();
  }

  void
  KirchhoffLoveC0ip::output_results(
    const std::string                                                  &file,
    const std::vector<std::pair<std::string, const Eigen::VectorXd *>> &fields) const
  {
    DealIiObjects o(resolution_.degree);
    make_mesh(o);
    write_nodal_fields(
      o.dof_handler,
      fields,
      [](const std::string &name) { return std::vector<std::string>{name}; },
      resolution_.degree,
      file);
  }

  // The uniform mesh and its dofs, numbered as deal.II distributes them (no renumbering:
  // output_results relies on the same numbering).
  void
  KirchhoffLoveC0ip::make_mesh(DealIiObjects &o) const
  {
    make_plate_mesh(o.triangulation, plate_, resolution_.cells_x, resolution_.cells_y);
    o.dof_handler.distribute_dofs(o.fe);
  }

  // The uniform mesh, the dofs and the flux sparsity pattern: the face terms couple the
  // dofs of the two cells that share a face.
  void
  KirchhoffLoveC0ip::setup_system(DealIiObjects &o)
  {
    make_mesh(o);
    n_dofs_ = o.dof_handler.n_dofs();
    DynamicSparsityPattern pattern(n_dofs_);
    DoFTools::make_flux_sparsity_pattern(o.dof_handler, pattern);
    o.sparsity.copy_from(pattern);
    o.mass.reinit(o.sparsity);
    o.bending.reinit(o.sparsity);
  }

  namespace
  {
    using CellIterator = typename DoFHandler<2>::active_cell_iterator;

    // The plate's coefficients in the bilinear forms: D, nu, rho h and the penalty's
    // c p (p + 1).
    struct FormCoefficients
    {
      double D, nu, rho_h, penalty;
    };

    // A cell's terms D [(1 - nu) H(phi_i) : H(phi_j) + nu tr H(phi_i) tr H(phi_j)] and
    // rho h phi_i phi_j.
    void
    assemble_cell(const FormCoefficients &c,
                  const CellIterator     &cell,
                  ScratchData            &scratch,
                  CopyData               &copy)
    {
      const double D = c.D, nu = c.nu, rho_h = c.rho_h;
      FEValues<2> &fv = scratch.fe_values;
      fv.reinit(cell);
      const unsigned int n = fv.dofs_per_cell;
      copy.mass.reinit(n, n);
      copy.stiffness.reinit(n, n);
      copy.dof_indices.resize(n);
      cell->get_dof_indices(copy.dof_indices);
      std::vector<Tensor<2, 2>> hessian(n);
      std::vector<double>       value(n), laplacian(n);
      for (const unsigned int q : fv.quadrature_point_indices())
        {
          for (unsigned int i = 0; i < n; ++i)
            {
              hessian[i]   = fv.shape_hessian(i, q);
              laplacian[i] = trace(hessian[i]);
              value[i]     = fv.shape_value(i, q);
            }
          const double dx = fv.JxW(q);
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              {
                copy.stiffness(i, j) += D *
                                        ((1 - nu) * scalar_product(hessian[i], hessian[j]) +
                                         nu * laplacian[i] * laplacian[j]) *
                                        dx;
                copy.mass(i, j) += rho_h * value[i] * value[j] * dx;
              }
        }
    }

    // An interior face's consistency, symmetry and penalty terms (the header's).
    void
    assemble_face(const FormCoefficients &c,
                  const CellIterator     &cell,
                  const unsigned int      f,
                  const unsigned int      sf,
                  const CellIterator     &neighbour,
                  const unsigned int      nf,
                  const unsigned int      nsf,
                  ScratchData            &scratch,
                  CopyData               &copy)
    {
      const double          D = c.D, nu = c.nu, penalty = c.penalty;
      FEInterfaceValues<2> &fiv = scratch.fe_interface_values;
      fiv.reinit(cell, f, sf, neighbour, nf, nsf);
      copy.faces.emplace_back();
      FaceCopyData      &face = copy.faces.back();
      const unsigned int n    = fiv.n_current_interface_dofs();
      face.joint_dof_indices  = fiv.get_interface_dof_indices();
      face.stiffness.reinit(n, n);
      // h_e: the larger extent of the two cells normal to the face.
      const double h =
        std::max(cell->extent_in_direction(GeometryInfo<2>::unit_normal_direction[f]),
                 neighbour->extent_in_direction(GeometryInfo<2>::unit_normal_direction[nf]));
      std::vector<double> slope_jump(n), moment(n);
      for (const unsigned int q : fiv.quadrature_point_indices())
        {
          const Tensor<1, 2> &normal = fiv.normal(q);
          for (unsigned int i = 0; i < n; ++i)
            {
              // [d_n phi_i] and {M_nn(phi_i)} = D [(1 - nu) n.{H}n + nu tr {H}].
              slope_jump[i]              = fiv.jump_in_shape_gradients(i, q) * normal;
              const Tensor<2, 2> hessian = fiv.average_of_shape_hessians(i, q);
              moment[i] = D * ((1 - nu) * (normal * (hessian * normal)) + nu * trace(hessian));
            }
          const double ds = fiv.JxW(q);
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              face.stiffness(i, j) += (-moment[i] * slope_jump[j] - moment[j] * slope_jump[i] +
                                       penalty / h * D * slope_jump[i] * slope_jump[j]) *
                                      ds;
        }
    }
  } // namespace

  // The cell terms and, on every interior face once, the face terms (assemble_cell,
  // assemble_face). Free edges have none.
  void
  KirchhoffLoveC0ip::assemble_system(DealIiObjects &o)
  {
    const int              p = resolution_.degree;
    const FormCoefficients c{plate_.flexural_rigidity_N_m(),
                             plate_.poissons_ratio,
                             plate_.mass_per_area_kg_m2(),
                             resolution_.penalty_factor * p * (p + 1)};
    auto cell_worker = [&](const CellIterator &cell, ScratchData &scratch, CopyData &copy) {
      assemble_cell(c, cell, scratch, copy);
    };
    auto face_worker = [&](const CellIterator &cell,
                           const unsigned int  f,
                           const unsigned int  sf,
                           const CellIterator &neighbour,
                           const unsigned int  nf,
                           const unsigned int  nsf,
                           ScratchData        &scratch,
                           CopyData           &copy) {
      assemble_face(c, cell, f, sf, neighbour, nf, nsf, scratch, copy);
    };

    AffineConstraints<double> no_constraints;
    no_constraints.close();
    auto copier = [&](const CopyData &copy) {
      no_constraints.distribute_local_to_global(copy.mass, copy.dof_indices, o.mass);
      no_constraints.distribute_local_to_global(copy.stiffness, copy.dof_indices, o.bending);
      for (const FaceCopyData &face : copy.faces)
        no_constraints.distribute_local_to_global(face.stiffness,
                                                  face.joint_dof_indices,
                                                  o.bending);
    };

    const ScratchData scratch(o.mapping, o.fe, resolution_.degree + 1);
    const CopyData    copy;
    MeshWorker::mesh_loop(o.dof_handler.begin_active(),
                          o.dof_handler.end(),
                          cell_worker,
                          copier,
                          scratch,
                          copy,
                          MeshWorker::assemble_own_cells |
                            MeshWorker::assemble_own_interior_faces_once,
                          nullptr,
                          face_worker);
    mass_    = to_eigen(o.mass);
    bending_ = to_eigen(o.bending);
  }

  // The dofs of each cell in lexicographic order, by the cell's index (i, j) on the mesh,
  // and the support points.
  void
  KirchhoffLoveC0ip::tabulate_cells(DealIiObjects &o)
  {
    const int                       per_cell = dofs_per_cell();
    const std::vector<unsigned int> hierarchic =
      FETools::lexicographic_to_hierarchic_numbering<2>(resolution_.degree);
    cell_dofs_.assign(resolution_.cells_x * resolution_.cells_y * per_cell, -1);
    std::vector<types::global_dof_index> local(per_cell);
    for (const auto &cell : o.dof_handler.active_cell_iterators())
      {
        const Point<2> centre = cell->center();
        const int      i      = static_cast<int>(centre[0] / cell_size_x());
        const int      j      = static_cast<int>(centre[1] / cell_size_y());
        cell->get_dof_indices(local);
        int *dofs = cell_dofs_.data() + (j * resolution_.cells_x + i) * per_cell;
        for (int lexicographic = 0; lexicographic < per_cell; ++lexicographic)
          dofs[lexicographic] = local[hierarchic[lexicographic]];
      }
    support_points_1d_ = lagrange_support_points_1d(o.fe, resolution_.degree);
  }
} // namespace graindamp
