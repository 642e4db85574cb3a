// sitewalk-bench run as a user runs it: every benchmark is listed and answers --help, a
// mistyped option is refused before any work, messages follow SITEWALK_LANG, and the quick
// benchmarks print the JSON figures their names promise.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/program_run.hpp"

namespace {

using BenchRun = sitewalk::test::ProgramRun;
using sitewalk::test::has;

BenchRun bench(const std::string& env, const std::string& args, bool with_stderr = true) {
    return sitewalk::test::runProgram(SITEWALK_BENCH, env, args, with_stderr);
}

const char* const kBenches[] = {"retrieval", "selection", "plan", "slam", "pipeline", "sim", "export", "go2"};

}  // namespace

TEST(BenchProgram, help_lists_every_benchmark_in_english_and_spanish) {
    const BenchRun en = bench("", "--help");
    EXPECT_EQ(en.rc, 0);
    EXPECT_TRUE(has(en, "Usage: sitewalk-bench <name> [--json] [options]")) << en.out;
    for (const char* name : kBenches) EXPECT_TRUE(has(en, std::string("  ") + name + " ")) << name << "\n" << en.out;
    EXPECT_TRUE(has(en, "SLAM accuracy and cost on the simulator sequences, PCL GICP as baseline")) << en.out;

    const BenchRun es = bench("SITEWALK_LANG=es", "--help");
    EXPECT_EQ(es.rc, 0);
    EXPECT_TRUE(has(es, "Uso: sitewalk-bench <nombre> [--json] [opciones]")) << es.out;
    EXPECT_FALSE(has(es, "SLAM accuracy and cost")) << es.out;

    // No benchmark named: the list, as a usage error.
    EXPECT_EQ(bench("", "").rc, 2);
}

TEST(BenchProgram, every_benchmark_answers_help_with_its_own_usage) {
    for (const char* name : kBenches) {
        const BenchRun help = bench("", std::string(name) + " --help");
        EXPECT_EQ(help.rc, 0) << name << "\n" << help.out;
        EXPECT_TRUE(has(help, std::string("sitewalk-bench ") + name + " ")) << name << "\n" << help.out;
        EXPECT_FALSE(has(help, SITEWALK_BENCH)) << "the usage line names the path, not the benchmark\n" << help.out;
        EXPECT_TRUE(has(help, "--json")) << name << "\n" << help.out;
    }
}

TEST(BenchProgram, a_mistyped_option_is_a_usage_error_that_names_the_benchmark) {
    for (const char* name : {"plan", "sim", "export", "go2"}) {
        const BenchRun r = bench("", std::string(name) + " --jsn");
        EXPECT_EQ(r.rc, 2) << name << "\n" << r.out;
        EXPECT_TRUE(has(r, std::string("sitewalk-bench ") + name + ": ")) << r.out;
        EXPECT_TRUE(has(r, "jsn")) << r.out;
        EXPECT_TRUE(has(r, std::string("Run 'sitewalk-bench ") + name + " --help' for its options.")) << r.out;
    }
    const BenchRun es = bench("SITEWALK_LANG=es", "plan --runs");
    EXPECT_EQ(es.rc, 2) << es.out;
    EXPECT_TRUE(has(es, "Ejecute 'sitewalk-bench plan --help' para ver sus opciones.")) << es.out;
}

TEST(BenchProgram, an_unknown_benchmark_is_a_usage_error_in_the_users_language) {
    const BenchRun en = bench("", "fly");
    EXPECT_EQ(en.rc, 2);
    EXPECT_TRUE(has(en, "sitewalk-bench: no benchmark named 'fly'.")) << en.out;
    const BenchRun es = bench("LANG=es_ES.UTF-8", "fly");
    EXPECT_EQ(es.rc, 2);
    EXPECT_TRUE(has(es, "no hay ninguna prueba llamada 'fly'")) << es.out;
}

// A mistyped benchmark option is refused at once (it used to be ignored and the whole SLAM
// bench, about 15 minutes, ran), in the user's language, with the usage line.
TEST(BenchProgram, slam_refuses_an_option_it_does_not_know_before_running_anything) {
    const BenchRun en = bench("", "slam --jsn");
    EXPECT_EQ(en.rc, 2);
    EXPECT_TRUE(has(en, "unknown option '--jsn'")) << en.out;
    EXPECT_TRUE(has(en, "Usage: sitewalk-bench slam")) << en.out;
    EXPECT_FALSE(has(en, "\"benchmark\"")) << en.out;
    const BenchRun es = bench("SITEWALK_LANG=es", "slam --max-seconds abc");
    EXPECT_EQ(es.rc, 2);
    EXPECT_TRUE(has(es, "--max-seconds necesita un número mayor que 0, no 'abc'")) << es.out;
    const BenchRun help = bench("", "slam --help");
    EXPECT_EQ(help.rc, 0);
    EXPECT_TRUE(has(help, "--lidar-only")) << help.out;
    const BenchRun ayuda = bench("SITEWALK_LANG=es", "slam --help");
    EXPECT_TRUE(has(ayuda, "Uso: sitewalk-bench slam")) << ayuda.out;
}

TEST(BenchProgram, go2_prints_its_figures_as_json) {
    const BenchRun r = bench("", "go2 --json --points 2000", false);
    ASSERT_EQ(r.rc, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("bench"), "go2");
    ASSERT_GE(j.at("results").size(), 3u);
    for (const auto& row : j.at("results")) {
        EXPECT_TRUE(row.at("ok").get<bool>()) << row.dump();
        EXPECT_GT(row.at("ms_per_sweep").get<double>(), 0.0) << row.dump();
    }
    EXPECT_EQ(bench("", "go2 --points 0").rc, 2);
}

TEST(BenchProgram, plan_prints_both_grids_and_both_algorithms_as_json) {
    const BenchRun r = bench("", "plan --json --runs 1", false);
    ASSERT_EQ(r.rc, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("benchmark"), "plan");
    ASSERT_EQ(j.at("results").size(), 4u) << j.dump(2);
    for (const auto& row : j.at("results")) {
        EXPECT_EQ(row.at("paths_found"), 1) << row.dump();
        EXPECT_GT(row.at("cpu_median_ms").get<double>(), 0.0) << row.dump();
        EXPECT_GT(row.at("path_length_median_m").get<double>(), 50.0) << row.dump();  // corner to corner, 5 cm cells
    }
    EXPECT_EQ(j.at("results")[0].at("grid"), "1000x1000");
    EXPECT_TRUE(j.at("results")[0].at("goal_met").is_boolean());
}

TEST(BenchProgram, export_times_every_format_with_the_mcap_recording) {
    const BenchRun r = bench("", "export --json --frames 8", false);
    ASSERT_EQ(r.rc, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("bench"), "export");
    for (const char* f : {"pdf", "html", "md", "csv", "json", "mcap"}) {
        EXPECT_GE(j.at(std::string(f) + "_ms").get<double>(), 0.0) << f;
        EXPECT_GT(j.at(std::string(f) + "_bytes").get<std::uint64_t>(), 0u) << f;
    }
    // Eight 640 x 480 JPEGs at least, base64 in the recording.
    EXPECT_GT(j.at("mcap_bytes").get<std::uint64_t>(), 8u * 4000u);
    EXPECT_TRUE(j.at("round_trip_identical").get<bool>());
}
