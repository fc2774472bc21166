#include "common/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/input_error.hpp"

namespace divesim::common {

std::string read_text_file(const std::filesystem::path& path) {
  const std::string where = location_prefix(path.string(), 0, 0);
  // A folder opens as a stream and then reads as empty: say what it is instead.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError({where + "cannot open: " + std::strerror(EISDIR)});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({where + "cannot open: " + std::strerror(errno)});
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError({where + "cannot read: " + std::strerror(errno)});
  return text.str();
}

}  // namespace divesim::common
