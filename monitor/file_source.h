#pragma once
// Payloads from a file: a sparkmonitor.log (plain or gzip, streamed in constant memory) or one
// of the text captures of shared/fixtures (tab-separated, read whole: they are small).

#include <filesystem>
#include <memory>

#include "monitor/payload_source.h"
#include "soccer/result.h"

namespace scorpius::cli {

Result<std::unique_ptr<PayloadSource>> openFileSource(const std::filesystem::path& path);

}  // namespace scorpius::cli
