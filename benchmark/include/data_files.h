// Reading ../shared/data, whose meshes and labels may be gzip-compressed (benchmark and test
// helper): a plain copy through zcat, named after the process so that two runs at once do
// not share it, and removed at exit.
#ifndef SP_BENCHMARK_DATA_FILES_H
#define SP_BENCHMARK_DATA_FILES_H

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

namespace sp_bench {

inline bool file_exists(const std::string& path) { return bool(std::ifstream(path)); }

// The copies made by this process, removed when it ends.
struct Temporary_copies
{
  std::set<std::string> paths;
  ~Temporary_copies()
  {
    for(const std::string& p : paths) std::remove(p.c_str());
  }
};

inline Temporary_copies& temporary_copies()
{
  static Temporary_copies copies;
  return copies;
}

// A private plain copy of the gzip file `gz_path` (its name ends with `suffix`), removed when
// the process ends; "" when it cannot be decompressed (the partial copy is removed at once).
inline std::string decompressed_copy(const std::string& gz_path, const std::string& suffix)
{
  static int copies = 0;
  const std::string tmp = "/tmp/sp_data_" + std::to_string(::getpid()) + "_" + std::to_string(copies++) + suffix;
  temporary_copies().paths.insert(tmp);
  if(std::system(("gzip -dc '" + gz_path + "' > '" + tmp + "' 2>/dev/null").c_str()) != 0)
  {
    std::remove(tmp.c_str());
    return "";
  }
  return tmp;
}

// `path` itself if it exists, else a plain copy of `path`.gz (its name ends with `suffix`),
// else "" (no such file, or a .gz that does not decompress).
inline std::string plain_copy(const std::string& path, const std::string& suffix)
{
  if(file_exists(path)) return path;
  if(!file_exists(path + ".gz")) return "";
  return decompressed_copy(path + ".gz", suffix);
}

} // namespace sp_bench

#endif // SP_BENCHMARK_DATA_FILES_H
