#pragma once
// The cutting test handed to another code (LAMMPS, docs/peer-cutting.md): a run's starting
// ground as a LAMMPS data file with the set-up as LAMMPS variables, and regolith's own cut of a
// run on a ground given as such a file (LAMMPS's packing, or our own exported one), with
// parameters overridden one at a time to follow LAMMPS's reading of the law.
#include <filesystem>
#include <string>
#include <vector>

#include "core/world.hpp"
#include "studies/parameters.hpp"

namespace regolith::studies {

// A cutting run of a study folder: its parameters (run.json) and its consolidated ground.
struct CuttingRunRecord {
  std::filesystem::path dir;
  std::string run_id;
  ParamSet params;
  std::filesystem::path consolidated_h5;
};
CuttingRunRecord loadCuttingRun(const std::filesystem::path& run_dir);

// LAMMPS's `damping tsuji` gives the normal dashpot eta = alpha(e) sqrt(m_eff k_n) with a
// polynomial alpha of its input e; ours is 2 xi sqrt(m_eff k_n). The input e whose alpha is
// 2 xi (0 < xi, alpha within the polynomial's range 0..1.2728). Pure.
double tsujiInputForDampingRatio(double xi);

// The run's law and set-up as LAMMPS `variable` lines (cut.vars, read by tests/peer/in.cutting).
// Throws where LAMMPS's granular model cannot express the run: vdW, a blade at an angle, a
// rolling dashpot, stiffness not given as the contact's, a blade with rolling or vdW.
std::string lammpsCutVariables(const ParamSet& p, const core::World& w, std::size_t blade_wall, double duration);

// Writes DIR/ground.data (the disks at the start of the cut) and DIR/cut.vars (the run's
// parameters with `overrides` applied). `ground`: the run's consolidated ground if empty, else a
// LAMMPS data file standing in for it.
void exportCutForLammps(const CuttingRunRecord& run, const std::string& ground, const ParamSet& overrides,
                        const std::filesystem::path& out);

// The consolidated world of the run's set-up with the disks of a LAMMPS data file (positions,
// radii, velocities, spins; no contact history), written as a checkpoint the cut starts from.
// Throws when a disk's density is not the run's or a disk lies outside the bin.
void groundFromLammps(const ParamSet& p, const std::string& data_file, const std::string& checkpoint_out);

// regolith's cut of the run into `out` (series.csv, result.json, ...; as a study run writes
// them), on `ground` (empty: the run's consolidated ground), `overrides` applied to its
// parameters. Refuses an `out` that already holds a finished cut.
void runPeerCut(const CuttingRunRecord& run, const std::string& ground, const ParamSet& overrides,
                const std::filesystem::path& out, int threads);

// LAMMPS's series of the cut (tests/peer/in.cutting's CSV, regolith's series columns) read as
// a regolith cut is: DIR/series.csv with the smoothed columns, DIR/result.json with the same
// reductions (peak, moments, arms, W, mean force) under the run's reading of a series.
void importLammpsSeries(const CuttingRunRecord& run, const std::string& lammps_csv, const std::filesystem::path& out);

// A finished cut of `run` (regolith's, with its peer.json overrides, or LAMMPS's read back)
// reduced again from its series.csv by this binary's reading (reduceRecordedSeriesAgain): the
// result.json columns it rewrote.
std::vector<std::string> reducePeerCutAgain(const CuttingRunRecord& run, const std::filesystem::path& cut_dir);

}  // namespace regolith::studies
