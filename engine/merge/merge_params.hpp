#pragma once
// Parameters of a map update (`adit merge`): how the update map B is aligned to the current
// map A (coarse-to-fine ECC on Gaussian-blurred wall images) and when the alignment is
// refused, how B is cleaned (the paper's close + small-component removal), which cells count
// as occupied / free, and how the changed region is outlined. Plain aggregates with
// defaults; visit() lists every field once for YAML and the GUI's parameter panel.

#include "engine/core/params.hpp"

namespace adit::merge {

struct AlignParams {
  double blur_sigma = 0.1;         ///< [m] Gaussian blur of the wall images at the finest level
  double coarse_blur_sigma = 0.6;  ///< [m] blur at the coarsest level (interpolated in between)
  double coarsest_cell = 0.4;      ///< [m] cell size of the coarsest pyramid level
  double finest_cell = 0.05;       ///< [m] cell size of the finest level (never finer than A's cells)
  int iterations = 30;             ///< ECC iterations per level
  double yaw_step_deg = 2.5;       ///< turns of the guess tried at the coarsest level (0: the guess only)
  double epsilon = 1e-5;           ///< ECC stop: change of the warp below this
  double margin = 4.0;             ///< [m] of A around B's placed footprint that is searched
  double min_correlation = 0.45;   ///< refuse below this ECC correlation at the finest level
  double min_overlap = 0.65;       ///< refuse when less of B's observed ground than this lies on A's known ground
  double max_correction = 3.0;     ///< [m] refuse a result farther than this from the initial guess
  double max_correction_deg = 10;  ///< refuse a result turned more than this from the initial guess
  double min_wall_omega = 0.7;     ///< refuse when A's and B's walls agree less than this outside the change
  int min_wall_component = 3;      ///< [cells] occupied specks smaller than this are ignored by the alignment
  double wall_depth = 0.15;        ///< [m] occupied cells this close to free ground are wall; deeper is rock
  double wall_agreement_tolerance = 0.10;  ///< [m] a wall this close to the other map's agrees
  double min_conditioning = 0.05;          ///< refuse when the walls pin the shift less than this in some direction
  double min_wall_agreement = 0.7;         ///< a low correlation is accepted when this share of walls agrees both ways
  int min_wall_cells = 50;                 ///< B needs at least this many occupied cells to be aligned

  template <class V>
  void visit(V& v) {
    v.field("blur_sigma", blur_sigma, {"m", "wall image blur at the finest level", 0.01, 5});
    v.field("coarse_blur_sigma", coarse_blur_sigma, {"m", "wall image blur at the coarsest level", 0.01, 10});
    v.field("coarsest_cell", coarsest_cell, {"m", "cell of the coarsest pyramid level", 0.01, 5});
    v.field("finest_cell", finest_cell, {"m", "cell of the finest pyramid level", 0.005, 5});
    v.field("iterations", iterations, {"", "ECC iterations per level", 1, 1000});
    v.field("yaw_step_deg", yaw_step_deg, {"deg", "turns of the guess tried at the coarsest level", 0, 90});
    v.field("epsilon", epsilon, {"", "ECC convergence threshold", 1e-10, 1e-1});
    v.field("margin", margin, {"m", "search margin around B's footprint", 0.5, 100});
    v.field("min_correlation", min_correlation, {"", "refuse below this correlation", 0, 1});
    v.field("min_overlap", min_overlap, {"", "share of B's ground A must know", 0, 1});
    v.field("max_correction", max_correction, {"m", "largest accepted shift from the initial guess", 0.01, 1000});
    v.field("max_correction_deg", max_correction_deg,
            {"deg", "largest accepted turn from the initial guess", 0.01, 180});
    v.field("min_wall_omega", min_wall_omega, {"", "refuse below this wall agreement outside the change", 0, 1});
    v.field("min_wall_component", min_wall_component,
            {"cells", "smaller occupied specks are not aligned on", 1, 10000});
    v.field("min_wall_cells", min_wall_cells, {"", "occupied cells B needs", 1, 1e9});
    v.field("wall_depth", wall_depth, {"m", "occupied cells this close to free ground are aligned on", 0.01, 10});
    v.field("wall_agreement_tolerance", wall_agreement_tolerance,
            {"m", "walls this close to the other map's agree (both-way check)", 0.01, 5});
    v.field("min_conditioning", min_conditioning,
            {"", "refuse when the walls pin the shift less than this in some direction (0..1)", 0, 1});
    v.field("min_wall_agreement", min_wall_agreement,
            {"", "share of walls agreeing both ways that accepts a low correlation", 0, 1});
  }
};

struct CleanParams {
  int close_size = 3;     ///< [cells] square kernel of the morphological close of occupied cells (0: none)
  int min_component = 3;  ///< [cells] occupied components (8-connected) smaller than this are dropped

  template <class V>
  void visit(V& v) {
    v.field("close_size", close_size, {"cells", "close kernel (0: no close)", 0, 51});
    v.field("min_component", min_component, {"cells", "smallest occupied component kept", 0, 10000});
  }
};

struct CellParams {
  double occupied_thresh = 0.65;  ///< a cell is occupied at or above (percent / 100)
  double free_thresh = 0.25;      ///< a cell is free at or below; in between (and -1) it is unknown

  template <class V>
  void visit(V& v) {
    v.field("occupied_thresh", occupied_thresh, {"", "occupied at or above", 0.5, 1});
    v.field("free_thresh", free_thresh, {"", "free at or below", 0, 0.5});
  }
};

struct DiffParams {
  int open_size = 5;          ///< [cells] changes thinner than this (wall noise) are not a change region
  double min_area = 0.5;      ///< [m^2] smallest change region reported
  double omega_margin = 0.5;  ///< [m] around a change's new ground left out of the overlap's omega
  int wall_tolerance = 2;     ///< [cells] a wall agrees with a wall of the other map this close

  template <class V>
  void visit(V& v) {
    v.field("open_size", open_size, {"cells", "thinner changes are noise", 1, 101});
    v.field("min_area", min_area, {"m^2", "smallest change region", 0, 1e6});
    v.field("omega_margin", omega_margin, {"m", "margin around new ground left out of omega", 0, 50});
    v.field("wall_tolerance", wall_tolerance, {"cells", "walls this close agree (wall omega)", 0, 20});
  }
};

struct MergeParams {
  AlignParams align;
  CleanParams clean;
  CellParams cells;
  DiffParams diff;

  template <class V>
  void visit(V& v) {
    visitGroup(v, "align", align, "registration of B to A (blurred-wall correlation, ECC)");
    visitGroup(v, "clean", clean, "cleaning of B (close, small components)");
    visitGroup(v, "cells", cells, "occupied / free thresholds");
    visitGroup(v, "diff", diff, "the changed region");
  }
};

}  // namespace adit::merge
