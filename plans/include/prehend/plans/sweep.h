#pragma once
// Sweeps for ergonomic assessment (paper 002 §6): the same grasp over a
// population of hand sizes and a set of products, each grasp evaluated
// (force closure, epsilon, volume). Each cell is an ordinary plan run on a
// generated scene: the product standing on a 0.90 m table in front of the
// right shoulder of a virtual human whose hand has the given length (the
// stature and hand breadth scale with it, in the reference body's
// proportions). Cells run in parallel on `jobs` threads; the results do
// not depend on the number of threads.

#include <limits>
#include <string>
#include <vector>

namespace prehend {

struct SweepProduct {
  std::string name;      ///< "cylinder_60"
  std::string shape;     ///< "cylinder" (dimension = diameter) or "prism" (dimension = side of the square section)
  double dimension = 0;  ///< m
  double height = 0.205; ///< m
  double mass = 0.3;     ///< kg
};

/// Paper 002 §6.2's eight products: cylinders of 40, 60, 100 and 165 mm
/// diameter and square prisms of 40, 60, 75 and 100 mm, all 205 mm tall.
std::vector<SweepProduct> paper_products();

struct SweepOptions {
  std::vector<double> hand_lengths;  ///< m
  std::vector<SweepProduct> products;
  std::string grasp_type = "medium-wrap";
  double friction = 1.0;  ///< μ of every product (paper 002 §5.1)
  int jobs = 2;
  std::string scene_dir;  ///< where the generated scene files go (kept, so any cell can be rerun)
};

struct SweepCell {
  double hand_length = 0, hand_breadth = 0, stature = 0;
  SweepProduct product;
  std::string grasp_type;
  bool success = false;
  std::string outcome;  ///< "success" or the failing behaviour's reason
  bool force_closure = false;
  double epsilon = 0, volume = 0;
  std::vector<int> touching_fingers;
  /// Whether the grasp holds the product (grasp_holding.h), the weight it
  /// could carry more, in weights (NaN: not checked), and the least grip (N).
  bool holds = false;
  double margin = std::numeric_limits<double>::quiet_NaN();
  double grip_force = 0.0;
  std::string scene_file;
};

/// One cell per hand length × product, hand-major. Throws InputError on bad options.
std::vector<SweepCell> run_sweep(const SweepOptions& options);

/// sweep.csv: one row per cell.
std::string sweep_csv(const std::vector<SweepCell>& cells);
/// An SVG plot of epsilon against the product dimension, cylinders and
/// prisms side by side, one curve per hand length (at most 8, evenly
/// picked, when there are more).
std::string sweep_svg(const std::vector<SweepCell>& cells);

}  // namespace prehend
