#include "app/run_records.h"

#include <filesystem>

#include "app/output_folder.h"
#include "common/atomic_file.h"
#include "common/digest.h"

namespace sulci {

FrameLedger::FrameLedger() : FrameLedger("frames", "frames", frame_index_of) {}

FrameLedger::FrameLedger(std::string name, std::string folder,
                         std::int64_t (*index_of)(const std::string&))
    : name_(std::move(name)), folder_(std::move(folder)), index_of_(index_of) {}

std::vector<std::int64_t> FrameLedger::indices(std::int64_t up_to_step) const {
  const std::int64_t up_to = every_ > 0 ? up_to_step / every_ : -1;
  std::vector<std::int64_t> out;
  for (const auto& entry : frames_)
    if (entry.first <= up_to) out.push_back(entry.first);
  return out;
}

void FrameLedger::add(std::int64_t index, const std::string& png_bytes) {
  frames_[index] = digest_bytes(png_bytes);
}

void FrameLedger::set_record(std::string text, std::int64_t every) {
  record_text_ = std::move(text);
  every_ = every;
}

RecordDigest FrameLedger::digest(std::int64_t up_to_step) const {
  const std::int64_t up_to = every_ > 0 ? up_to_step / every_ : -1;
  RecordDigest d{name_, 0, digest_bytes(record_text_)};
  for (const auto& [index, file] : frames_) {
    if (index > up_to) break;
    d.digest = digest_number(file, digest_number(std::uint64_t(index), d.digest));
    ++d.count;
  }
  return d;
}

bool FrameLedger::load(const std::string& dir, std::string record_text, std::int64_t every,
                       std::int64_t up_to_step, std::string* error) {
  namespace fs = std::filesystem;
  frames_.clear();
  set_record(std::move(record_text), every);
  const std::int64_t up_to = every > 0 ? up_to_step / every : -1;
  const std::string folder = dir + "/" + folder_;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::int64_t index = index_of_(entry.path().filename().string());
    if (index < 0 || index > up_to) continue;
    std::string bytes;
    if (!read_whole_file(entry.path().string(), &bytes)) {
      *error = entry.path().string() + " cannot be read";
      return false;
    }
    add(index, bytes);
  }
  if (ec) {
    *error = folder + " cannot be listed: " + ec.message();
    return false;
  }
  return true;
}

std::vector<RecordDigest> run_records(const StepTable& energy, const StepTable* protocol,
                                      const FrameLedger* frames, std::int64_t up_to_step,
                                      const FrameLedger* series) {
  std::vector<RecordDigest> out{{"energy.csv", energy.size(), energy.digest()}};
  if (protocol) out.push_back({"protocol.csv", protocol->size(), protocol->digest()});
  if (frames && !frames->empty()) out.push_back(frames->digest(up_to_step));
  if (series && !series->empty()) out.push_back(series->digest(up_to_step));
  return out;
}

bool same_run_records(const std::vector<RecordDigest>& stored,
                      const std::vector<RecordDigest>& found, std::string* error) {
  auto find = [](const std::vector<RecordDigest>& list, const std::string& name) {
    for (const RecordDigest& r : list)
      if (r.name == name) return &r;
    return static_cast<const RecordDigest*>(nullptr);
  };
  // The folders' records are named by the file that says how they were written.
  const auto unit_of = [](const std::string& name) {
    return name == "frames" ? "frames" : name == "vtu" ? "files" : "rows";
  };
  const auto file_of = [](const std::string& name) {
    return name == "frames" ? std::string("frames/frames.json")
           : name == "vtu"  ? std::string("vtu/series.json")
                            : name;
  };
  for (const RecordDigest& s : stored) {
    const char* unit = unit_of(s.name);
    const RecordDigest* f = find(found, s.name);
    if (!f) {
      *error = file_of(s.name) + " is missing: the checkpoint's run had written " +
               std::to_string(s.count) + " " + unit;
      return false;
    }
    if (f->count != s.count) {
      *error = s.name + " holds " + std::to_string(f->count) + " " + unit +
               " up to the checkpoint's step, the run had written " + std::to_string(s.count);
      return false;
    }
    if (f->digest != s.digest) {
      *error = s.name + " differs from what the run wrote up to the checkpoint's step (its " +
               std::to_string(s.count) + " " + unit + " were edited or replaced)";
      return false;
    }
  }
  for (const RecordDigest& f : found)
    if (!find(stored, f.name)) {
      *error = f.name + " is not part of the checkpoint's run (it wrote none)";
      return false;
    }
  return true;
}

}  // namespace sulci
