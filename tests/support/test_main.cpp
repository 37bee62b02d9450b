#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>
#include <string_view>

#include "random_seed.hpp"

namespace {
// Reseeds the shared generator from the test case's name before each case,
// so a case draws the same numbers whether it runs alone (as CTest runs it)
// or after others, and under any standard library (seedOf, not std::hash).
struct ReseedPerTestCase : doctest::IReporter {
    explicit ReseedPerTestCase(const doctest::ContextOptions&) {}
    void report_query(const doctest::QueryData&) override {}
    void test_run_start() override {}
    void test_run_end(const doctest::TestRunStats&) override {}
    void test_case_start(const doctest::TestCaseData& data) override {
        versor::test::reseed(versor::test::seedOf(data.m_name));
    }
    void test_case_reenter(const doctest::TestCaseData&) override {}
    void test_case_end(const doctest::CurrentTestCaseStats&) override {}
    void test_case_exception(const doctest::TestCaseException&) override {}
    void subcase_start(const doctest::SubcaseSignature&) override {}
    void subcase_end() override {}
    void log_assert(const doctest::AssertData&) override {}
    void log_message(const doctest::MessageData&) override {}
    void test_case_skipped(const doctest::TestCaseData&) override {}
};
}  // namespace

DOCTEST_REGISTER_LISTENER("reseed", 1, ReseedPerTestCase);

// --versor-backend=NAME sets VERSOR_BACKEND for the tests and every versor
// they start: CTest runs the render tests once per GL backend with it
// (an argument rather than an environment property, because doctest's test
// discovery tells the runs apart by their arguments). doctest ignores it.
int main(int argc, char** argv) {
    constexpr std::string_view option = "--versor-backend=";
    for (int i = 1; i < argc; ++i)
        if (const std::string_view a = argv[i]; a.starts_with(option))
            ::setenv("VERSOR_BACKEND", std::string(a.substr(option.size())).c_str(), 1);
    doctest::Context context(argc, argv);
#ifdef VERSOR_TEST_SUITE_FILTER
    // The render tests are two programs from the same cases: one runs the
    // cases that draw (once per GL backend), the other those in the suite
    // "without-gl" (once); tests/render/CMakeLists.txt.
    context.addFilter(VERSOR_TEST_SUITE_FILTER, "without-gl");
#endif
    return context.run();
}
