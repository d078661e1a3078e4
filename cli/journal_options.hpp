// --shard and --merge, once, for the commands whose runs go through one run journal (calibrate, diagnose,
// sensitivity): N processes of a job array share the journal (soils/src/run_cache.hpp, RunCache::share), then
// one merge makes no run, checks the journal is complete and clean, and writes the outputs.
#pragma once

#include "soils/src/run_cache.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace soildem::cli {

struct JournalOptions {
    std::string shard;
    bool merge = false;

    void add_to(CLI::App* cmd) {
        cmd->add_option("--shard", shard, "I/N: one of N processes sharing the run journal (a job array): it makes the N-th "
                        "part of each stage's runs starting at I, then any run no other process is making, so every shard "
                        "ends with the whole result")
            ->check([](const std::string& text) {  // refused before anything is written
                try {
                    parse_shard(text);
                    return std::string();
                } catch (const std::exception& e) {
                    return std::string(e.what());
                }
            });
        cmd->add_flag("--merge", merge, "make no run: write the outputs from the journal the shards filled, refusing if a "
                      "run is missing, was made twice or is of another configuration");
    }
    /// Before the command's runs.
    void apply(RunCache& cache) const {
        if (!shard.empty()) cache.share(parse_shard(shard));
        if (merge) cache.require_complete();
    }
    /// Held while the command writes its outputs into `dir`: every shard writes them, one after another.
    RunLock outputs(const std::string& dir) const { return output_lock(dir, "outputs"); }
    /// After them: the journal's check on stderr for a shard or a merge; a merge refuses an unclean journal.
    void finish(RunCache& cache, const std::string& journal) const {
        if (shard.empty() && !merge) return;
        const JournalCheck check = check_journal(cache);
        std::fprintf(stderr, "%s\n", check.line(journal).c_str());
        if (merge && !check.clean()) throw std::runtime_error("merge refused: " + check.line(journal));
    }
};

}  // namespace soildem::cli
