// prehend sweep: the same grasp over hand sizes and products (paper 002 §6).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.h"
#include "prehend/engine/text_format.h"
#include "prehend/engine/error.h"
#include "prehend/engine/recording.h"
#include "prehend/plans/sweep.h"

namespace prehend::cli {
namespace {

struct SweepCommandOptions {
  std::string out = "out/sweep";
  std::vector<double> hand_lengths;
  int hands = 5;
  double min_hand = 0.165, max_hand = 0.205;
  std::vector<std::string> products;
  std::string type = "medium-wrap";
  double mu = 1.0;
  int jobs = 0;
  bool quiet = false;
};

// "cylinder:60" or "prism:75" (millimetres), or "paper" for paper 002's eight.
std::vector<SweepProduct> parse_products(const std::vector<std::string>& specs) {
  if (specs.empty()) return paper_products();
  std::vector<SweepProduct> out;
  for (const std::string& spec : specs) {
    if (spec == "paper") {
      for (const SweepProduct& p : paper_products()) out.push_back(p);
      continue;
    }
    const auto colon = spec.find(':');
    double mm = 0.0;
    std::istringstream in(colon == std::string::npos ? "" : spec.substr(colon + 1));
    const std::string shape = spec.substr(0, colon);
    if (colon == std::string::npos || !(in >> mm) || !(mm > 5.0 && mm < 400.0) || (shape != "cylinder" && shape != "prism"))
      throw InputError("--product must be cylinder:MM, prism:MM (5 .. 400 mm) or paper, got '" + spec + "'");
    char name[48];
    std::snprintf(name, sizeof name, "%s_%.0f", shape.c_str(), mm);
    out.push_back({name, shape, mm / 1000.0});
  }
  return out;
}

}  // namespace

Action add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepCommandOptions>();
  CLI::App* c = app.add_subcommand("sweep", "Grasp products of several sizes with hands of several sizes; write sweep.csv and sweep.svg");
  c->add_option("--out", o->out, "Output folder")->default_str("out/sweep");
  c->add_option("--hand-length", o->hand_lengths, "Hand lengths in metres (repeatable); default: --hands evenly from --min-hand to --max-hand");
  c->add_option("--hands", o->hands, "How many hand lengths")->check(CLI::Range(1, 1000))->default_str("5");
  c->add_option("--min-hand", o->min_hand, "Shortest hand (m; 0.165: a 5th-percentile woman)")->default_str("0.165");
  c->add_option("--max-hand", o->max_hand, "Longest hand (m; 0.205: a 95th-percentile man)")->default_str("0.205");
  c->add_option("--product", o->products, "cylinder:MM, prism:MM or paper (repeatable; default: paper 002's eight)");
  c->add_option("--type", o->type, "Grasp type")->default_str("medium-wrap");
  c->add_option("--mu", o->mu, "Friction coefficient of the products")->check(CLI::Range(0.0, 5.0))->default_str("1");
  c->add_option("--jobs", o->jobs, "Threads (default: the number of cores)")->check(CLI::Range(0, 256));
  c->add_flag("--quiet", o->quiet, "Print nothing but errors");
  return [=]() -> int {
    SweepOptions s;
    s.hand_lengths = o->hand_lengths;
    if (s.hand_lengths.empty())
      for (int k = 0; k < o->hands; ++k)
        s.hand_lengths.push_back(o->hands == 1 ? o->min_hand : o->min_hand + (o->max_hand - o->min_hand) * k / (o->hands - 1));
    s.products = parse_products(o->products);
    s.grasp_type = o->type;
    s.friction = o->mu;
    s.jobs = o->jobs > 0 ? o->jobs : std::max(1u, std::thread::hardware_concurrency());
    const std::filesystem::path dir(o->out);
    s.scene_dir = (dir / "scenes").string();
    const std::vector<SweepCell> cells = run_sweep(s);
    write_file_atomically((dir / "sweep.csv").string(), sweep_csv(cells));
    write_file_atomically((dir / "sweep.svg").string(), sweep_svg(cells));
    if (!o->quiet) {
      std::printf("%-10s %-14s %-9s %-6s %-9s %-6s %-8s %s\n", "hand (mm)", "product", "fingers", "FC", "epsilon", "holds",
                  "margin", "outcome");
      for (const SweepCell& cell : cells) {
        std::string fingers;
        for (int f : cell.touching_fingers) fingers += std::to_string(f);
        const std::string margin = std::isfinite(cell.margin) ? format_text("%.2f", cell.margin) : "-";
        std::printf("%-10.0f %-14s %-9s %-6s %-9.4f %-6s %-8s %s\n", cell.hand_length * 1000, cell.product.name.c_str(),
                    fingers.c_str(), cell.force_closure ? "yes" : "no", cell.epsilon, cell.holds ? "yes" : "no",
                    margin.c_str(), cell.outcome.c_str());
      }
      std::printf("  wrote %s, %s and %zu scenes in %s\n", (dir / "sweep.csv").string().c_str(),
                  (dir / "sweep.svg").string().c_str(), cells.size(), s.scene_dir.c_str());
    }
    return 0;
  };
}

}  // namespace prehend::cli
