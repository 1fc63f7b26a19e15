// `ppc_eval score --dataset DIR --split NAME --results FILE [--results FILE ...] [--targets FILE]
// [--obj 1,5,...] [--symmetric ids] [--json OUT] [--table md|latex|csv] [--out DIR]
// [--instances OUT.csv] [--bop auto|on|off] [--no-vsd] [--mssd-th ..] [--mspd-th ..] [--vsd-tau ..]
// [--vsd-th ..] [--vsd-delta MM] [--im-width PX]`:
// scores BOP results CSVs without refining (paper section 4.2, ARCHITECTURE.md "Metric
// definitions"): ADD(-S)-0.1d, ADD-0.1d, reproj(-s)-5px, 5cm/5deg(-s) per object, and the BOP 19
// average recalls AR_VSD, AR_MSSD, AR_MSPD, AR (core/metrics/bop_recall.h), one column per results
// file (a folder of `refine --num-shards` shard CSVs + sidecars is checked and merged like `ppc_eval
// merge` into one column, docs/scaling.md). Prints the tables (Markdown unless --table says otherwise) and a one-line
// summary.
// --json writes the recalls (one results file: the flat JSON of RecallJson; several: keyed by
// column name); --out DIR writes scores.json, scores.md, scores.tex, scores.csv and
// instances_<column>.csv per results file; --instances the per-instance CSV of one results file.
// BOP metrics (--bop auto): scored when every scored frame has scene_gt_info.json (visib_fract) and
// the image width is known (--im-width, else <dataset>/camera.json "width"); otherwise a `warning:`
// line says why and they are null ("-"); --bop on turns that into an error. VSD needs the split's
// depth/ folders (a `warning:` and null without them) and renders with the EGL renderer; --no-vsd
// skips it. Everything is read and scored before anything is written, and every file is written
// atomically: bad input throws (IoError/ConfigError naming the file, record and field) and leaves
// no output behind. `--objects` is a deprecated alias of --obj.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/metrics/recall.h"
#include "core/metrics/tables.h"
#include "core/util/enum_names.h"

namespace ppc {

// Whether the BOP 19 metrics are scored: auto (when scene_gt_info and the image width are there,
// else a warning and null), on (else an error), off.
enum class BopMetricsMode { kAuto, kOn, kOff };

inline const EnumNameTable<BopMetricsMode>& EnumNames(BopMetricsMode) {
  static const EnumNameTable<BopMetricsMode> names = {
      {BopMetricsMode::kAuto, "auto"}, {BopMetricsMode::kOn, "on"}, {BopMetricsMode::kOff, "off"}};
  return names;
}

struct ScoreOptions {
  std::string dataset;                         // BOP dataset root (models/ + split folders)
  std::string split;                           // split folder, e.g. test
  std::vector<std::string> results;            // BOP results CSVs or folders of shards (merged), one column each
  std::string targets;                         // test_targets_bop19.json-style file; empty: every GT instance
  std::vector<int> objects;                    // --obj: scored objects; empty: every object in the target frames
  bool symmetric_given = false;                // --symmetric was passed (even empty)
  std::vector<int> symmetric;                  // with symmetric_given: exactly these objects use ADD-S
  std::string json;                            // output JSON path (optional)
  TableFormat table = TableFormat::kMarkdown;  // printed table: md, latex or csv
  std::string out;                             // output folder for scores.{json,md,tex,csv} (optional)
  std::string instances;                       // per-instance CSV path (optional; one results file)
  BopMetricsMode bop = BopMetricsMode::kAuto;  // BOP 19 metrics: auto, on or off
  bool no_vsd = false;                         // --no-vsd: skip VSD
  int im_width = 0;                            // px for MSPD; 0: <dataset>/camera.json "width"
  std::string vsd_dump;                        // hidden --vsd-dump DIR: depth arrays for tools/check_bop_metrics.py
  MetricOptions metrics;                       // thresholds (paper values by default)
  BopOptions bop_metrics;                      // BOP 19 thresholds (BOP's values by default; image_width unused)
  // ConfigError for a missing --dataset/--split/--results, a non-positive threshold, or --instances with several
  // results files.
  void Check() const;
};

// Adds the `score` subcommand to `app`; its callback runs RunScore.
void SetupScore(CLI::App& app);

// Scores, prints, writes; returns 0. Throws on bad input (before any output is written).
int RunScore(const ScoreOptions& options);

}  // namespace ppc
