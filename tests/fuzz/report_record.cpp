// Fuzz target: a check's report record (report.json), as `versor accept` and
// `versor report merge` read one from a CI artifact: parsed, every field
// checked, and a record it accepts written again and read back as the same.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "versor/regression/report_record.hpp"

using namespace versor;  // the libraries by their own names: io::, sequence::, image::, base::

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto record = regression::parseReportRecord(text, "report.json", "report");
    if (!record) return 0;
    // Every path it joined to the report folder stays in it.
    for (const regression::SceneRecord& s : record->scenes) {
        if (!regression::isPlainName(s.check.name)) __builtin_trap();
        for (const regression::FrameCheck& f : s.check.outcome.frames)
            if (!regression::isPlainName(f.fileName) || (!f.actualPath.empty() && f.actualPath.rfind("report/", 0) != 0) ||
                f.actualPath.find("/../") != std::string::npos)
                __builtin_trap();
    }
    // What accept and merge write from it must read back whole and the same.
    const std::string again = regression::reportRecordJson(*record, "report");
    const auto back = regression::parseReportRecord(again, "report.json", "report");
    if (!back || regression::reportRecordJson(*back, "report") != again) __builtin_trap();
    return 0;
}
