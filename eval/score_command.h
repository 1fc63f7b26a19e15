// `ppc_eval score --dataset DIR --split NAME --results FILE [--results FILE ...] [--targets FILE]
// [--objects 1,5,...] [--symmetric ids] [--json OUT] [--table md|latex|csv] [--out DIR]`:
// scores BOP results CSVs without refining (paper section 4.2, ARCHITECTURE.md "Metric
// definitions"): ADD(-S)-0.1d, ADD-0.1d, reproj(-s)-5px, 5cm/5deg(-s) per object, one column per
// results file. Prints the table (Markdown unless --table says otherwise) and a one-line summary.
// --json writes the recalls (one results file: the flat JSON of RecallJson; several: keyed by
// column name); --out DIR writes scores.json, scores.md, scores.tex and scores.csv. Everything is
// read and scored before anything is written, and every file is written atomically: bad input
// throws (IoError/ConfigError naming the file, record and field) and leaves no output behind.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/metrics/recall.h"

namespace ppc {

struct ScoreOptions {
  std::string dataset;               // BOP dataset root (models/ + split folders)
  std::string split;                 // split folder, e.g. test
  std::vector<std::string> results;  // BOP results CSVs, one table column each
  std::string targets;               // test_targets_bop19.json-style file; empty: every GT instance
  std::vector<int> objects;          // scored objects; empty: every object in the target frames
  bool symmetric_given = false;      // --symmetric was passed (even empty)
  std::vector<int> symmetric;        // with symmetric_given: exactly these objects use ADD-S
  std::string json;                  // output JSON path (optional)
  std::string table = "md";          // printed table: md, latex or csv
  std::string out;                   // output folder for scores.{json,md,tex,csv} (optional)
  MetricOptions metrics;             // thresholds (paper values by default)
  // ConfigError for a missing --dataset/--split/--results or an unknown table format.
  void Check() const;
};

// Adds the `score` subcommand to `app`; its callback runs RunScore.
void SetupScore(CLI::App& app);

// Scores, prints, writes; returns 0. Throws on bad input (before any output is written).
int RunScore(const ScoreOptions& options);

}  // namespace ppc
