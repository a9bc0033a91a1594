// Writes the malformed-archive catalogue of engine/archive/test/archive_fixtures.hpp to a folder,
// for the CLI test: <id>.pdk with <id>.expect (error code, then one message fragment a line),
// cases.txt (the ids) and good.pdk. Cases that need tighter limits than `pdk validate` uses are
// left to the unit test.

#include <fstream>
#include <iostream>

#include "engine/archive/test/archive_fixtures.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " OUTPUT_DIR\n";
    return 2;
  }
  namespace fs = std::filesystem;
  using namespace pdk::archive::test;
  const fs::path out = argv[1];
  try {
    fs::remove_all(out);
    fs::create_directories(out);
    writeZip(out / "good.pdk", goodEntries());
    std::ofstream cases(out / "cases.txt");
    for (const auto& c : malformedCatalogue()) {
      if (c.limits) continue;
      c.write(out / (c.id + ".pdk"));
      std::ofstream expect(out / (c.id + ".expect"));
      expect << pdk::toString(c.code) << "\n";
      for (const auto& fragment : c.expected) expect << fragment << "\n";
      cases << c.id << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "make_archive_catalogue: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
