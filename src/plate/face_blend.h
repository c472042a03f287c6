// A surface whose slopes do not jump across cell faces, for what a contact reads.
//
// The slopes of a C0 finite-element field, and of a bilinear interpolant, jump across cell
// faces. A contact reads its normal and loads its moment (the offset of its contact point
// from the particle's centre, plate_model.h) through the surface's slopes, so a particle
// resting on a face (a sphere at the centre of a mesh or grid of even cells) would read its
// normal flip from one side to the other at every step as round-off moves it across: a
// chatter of its tilt and of its load's moment that feeds the plate (a lead sphere resting
// at the paper's plate's centre made 0.7 pW so on `modal`, 4.5 pW on `fem`, and kept its
// plate ringing). So the surface a backend gives at a point (its height, slopes and loads)
// is the cells' fields blended across faces, as contact mechanics smooths a faceted surface
// (Wriggers, Computational Contact Mechanics, ch. 9): within face_blend_width of a cell's
// size of a face between two cells,
//     w~ = beta w_own + (1 - beta) w_neighbour,   beta = (1 + g(d / b)) / 2,
// with d the distance into the own cell, b the band's width, g(u) = (3u - u^3) / 2 (odd,
// g(1) = 1, g'(1) = 0) and w_neighbour the neighbour's polynomial a little beyond its face;
// tensor-wise near a corner; the slopes are w~'s own derivatives, beta's included. The
// field is w everywhere but in the bands, it equals w at the faces (C0), and its slopes are
// continuous across them (at a face both cells' mean, at a band's edge the own cell's): a
// C1 surface a contact can rest on. The loads act through the same weights, so that their
// work is what the contact sees. In a band the slopes change over its width, fast: `modal`
// reuses a cached shape there only over a radius smaller by face_blend_width.
#pragma once

#include <array>

namespace graindamp
{
  constexpr double face_blend_width = 1e-3;

  // A cell's share in the blend along one direction: its offset from the own cell (0, or -1
  // or +1 for a neighbour), its weight, and the weight's derivative in the own cell's
  // reference coordinate t. A weight 0 marks an unused slot.
  struct BlendShare
  {
    int    offset;
    double weight, d_weight;
  };

  // At the reference coordinate t in [0, 1] of cell `index` of `cells`.
  inline std::array<BlendShare, 2>
  face_blend(const double t, const int index, const int cells)
  {
    const double b  = face_blend_width;
    auto         g  = [](const double u) { return 0.5 * (3 * u - u * u * u); };
    auto         dg = [](const double u) { return 1.5 * (1 - u * u); };
    if (t < b && index > 0)
      {
        const double u = t / b;
        return {{{0, 0.5 * (1 + g(u)), 0.5 * dg(u) / b}, {-1, 0.5 * (1 - g(u)), -0.5 * dg(u) / b}}};
      }
    if (t > 1 - b && index < cells - 1)
      {
        const double u = (1 - t) / b;
        return {{{0, 0.5 * (1 + g(u)), -0.5 * dg(u) / b}, {1, 0.5 * (1 - g(u)), 0.5 * dg(u) / b}}};
      }
    return {{{0, 1.0, 0.0}, {0, 0.0, 0.0}}};
  }

  // A cell's share in the blend of a quadrilateral cell: its offsets (di, dj) from the own
  // cell, its weight beta = bx by, and beta's derivatives in the own cell's reference
  // coordinates (t, s). A weight 0 marks an unused slot.
  struct CellShare
  {
    int    di, dj;
    double weight, d_weight_dt, d_weight_ds;
  };

  // At (t, s) in cell (i, j) of cells_x x cells_y: the tensor product of the two
  // directions' blends (up to four cells near a corner).
  inline std::array<CellShare, 4>
  cell_blend(const double t,
             const int    i,
             const int    cells_x,
             const double s,
             const int    j,
             const int    cells_y)
  {
    std::array<CellShare, 4> shares{};
    int                      k = 0;
    for (const BlendShare &x : face_blend(t, i, cells_x))
      for (const BlendShare &y : face_blend(s, j, cells_y))
        shares[k++] = {
          x.offset, y.offset, x.weight * y.weight, x.d_weight * y.weight, x.weight * y.d_weight};
    return shares;
  }

  // True if the reference coordinate t in [0, 1] lies in a band (within face_blend_width of
  // an inner face: `index` of `cells`), or within `margin` of one.
  inline bool
  in_face_band(const double t, const int index, const int cells, const double margin = 0)
  {
    return (t < face_blend_width + margin && index > 0) ||
           (t > 1 - face_blend_width - margin && index < cells - 1);
  }
} // namespace graindamp
