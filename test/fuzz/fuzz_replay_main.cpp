// A main() for the fuzz target without libFuzzer, so the default compiler (g++) runs it
// in CI: it replays every file given (seed corpus, regressions), then feeds the target
// pseudo-random mutations of them, from a fixed seed, until a count or a time limit.
//   fuzz_tube_file_replay [--seed S] [--mutations N] [--max-seconds T] FILE_OR_FOLDER...
// Each input is saved to fuzz_last_input (in the working folder) before it runs, so the
// one that aborted can be replayed alone: fuzz_tube_file_replay fuzz_last_input.
//
// The mutations know the text formats a little: besides flipping, inserting, erasing,
// repeating and splicing bytes, they replace numbers with hostile ones (0, -1, huge
// counts, 1e308, 1e-308, nan, inf) and, on an OFF file, move vertices onto each other
// or onto edges, flip, repeat, drop and rewire faces, and write the header's counts to
// match, so the mutants reach the checks and the parameterizers, not only the parser.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using Bytes = std::string;

void collect(const std::string& path, std::vector<std::string>& files)
{
  struct stat s;
  if(::stat(path.c_str(), &s) != 0)
  {
    std::fprintf(stderr, "fuzz_tube_file_replay: no such file or folder '%s'\n", path.c_str());
    std::exit(2);
  }
  if(!S_ISDIR(s.st_mode))
  {
    files.push_back(path);
    return;
  }
  DIR* dir = ::opendir(path.c_str());
  std::vector<std::string> entries;
  while(dirent* e = ::readdir(dir))
  {
    const std::string name = e->d_name;
    if(name.empty() || name[0] == '.' || name == "README.md")
      continue;
    entries.push_back(path + "/" + name);
  }
  ::closedir(dir);
  std::sort(entries.begin(), entries.end()); // the order readdir gives is not stable
  for(const std::string& entry : entries)
    collect(entry, files);
}

Bytes read_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void run(const Bytes& input)
{
  {
    std::ofstream last("fuzz_last_input", std::ios::binary);
    last << input;
  }
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

// --- mutations ---

using Random = std::mt19937_64;

std::size_t pick(Random& random, std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(random); }

const char* const hostile_numbers[] = {"0", "-1", "1", "2", "3", "4", "65536", "2147483647", "2147483648",
                                       "4294967295", "4294967296", "18446744073709551615", "9999999999999",
                                       "1e308", "-1e308", "1e-308", "4.9e-324", "1e999", "nan", "inf", "-inf",
                                       "-0", "0.5", "1e6", "1e-6", "3.0000000000000004"};

/// The positions and lengths of the number tokens of a text.
std::vector<std::pair<std::size_t, std::size_t>> number_tokens(const Bytes& s)
{
  std::vector<std::pair<std::size_t, std::size_t>> tokens;
  for(std::size_t i = 0; i < s.size();)
  {
    const bool start = (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '-' || s[i] == '.') &&
                       (i == 0 || std::isspace(static_cast<unsigned char>(s[i - 1])));
    if(!start)
    {
      ++i;
      continue;
    }
    std::size_t j = i;
    while(j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])))
      ++j;
    tokens.emplace_back(i, j - i);
    i = j;
  }
  return tokens;
}

/// A simple OFF file as points and faces, when the text is one (no colors, no comments).
struct Off
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<long long>> faces;
};

bool parse_off(const Bytes& s, Off& off)
{
  std::istringstream in(s);
  std::string keyword;
  long long nv = 0, nf = 0, ne = 0;
  if(!(in >> keyword >> nv >> nf >> ne) || keyword != "OFF" || nv < 0 || nf < 0 || nv > 100000 || nf > 100000)
    return false;
  off.points.resize(nv);
  for(auto& p : off.points)
    if(!(in >> p[0] >> p[1] >> p[2]))
      return false;
  off.faces.resize(nf);
  for(auto& f : off.faces)
  {
    long long n = 0;
    if(!(in >> n) || n < 0 || n > 64)
      return false;
    f.resize(n);
    for(auto& i : f)
      if(!(in >> i))
        return false;
  }
  return true;
}

Bytes write_off(const Off& off, int precision)
{
  std::ostringstream out;
  out.precision(precision);
  out << "OFF\n" << off.points.size() << ' ' << off.faces.size() << " 0\n";
  for(const auto& p : off.points)
    out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const auto& f : off.faces)
  {
    out << f.size();
    for(long long i : f)
      out << ' ' << i;
    out << '\n';
  }
  return out.str();
}

/// One mutation of an OFF soup that keeps it well formed.
void mutate_off(Off& off, Random& random)
{
  const std::size_t nv = off.points.size(), nf = off.faces.size();
  if(nv == 0 || nf == 0)
    return;
  auto vertex = [&]() { return pick(random, nv); };
  auto face = [&]() { return pick(random, nf); };
  std::uniform_real_distribution<double> unit(0, 1);
  switch(pick(random, 14))
  {
  case 0: off.points[vertex()] = off.points[vertex()]; break; // two vertices at one place
  case 1: { // a vertex onto (or next to) the segment of two others
    const auto a = off.points[vertex()], b = off.points[vertex()];
    const double t = unit(random), gap = std::pow(10.0, -double(pick(random, 17)));
    auto& p = off.points[vertex()];
    for(int k = 0; k < 3; ++k)
      p[k] = a[k] + t * (b[k] - a[k]) + gap * (p[k] - a[k] - t * (b[k] - a[k]));
    break;
  }
  case 2: { auto& f = off.faces[face()]; if(f.size() >= 2) std::swap(f[0], f[1]); break; } // flip
  case 3: off.faces.push_back(off.faces[face()]); break;                                   // repeat
  case 4: off.faces.erase(off.faces.begin() + face()); break;                              // hole
  case 5: { auto& f = off.faces[face()]; if(!f.empty()) f[pick(random, f.size())] = (long long)vertex(); break; }
  case 6: off.faces.push_back({(long long)vertex(), (long long)vertex(), (long long)vertex()}); break;
  case 7: { auto& f = off.faces[face()]; f.push_back((long long)vertex()); break; }        // a quad
  case 8: off.points.push_back(off.points[vertex()]); break;                               // isolated
  case 9: { // scale or move everything: far away, tiny, huge
    const double scale = std::pow(10.0, double(int(pick(random, 13)) - 6) * 2);
    const double offset = unit(random) < 0.5 ? 0.0 : std::pow(10.0, double(pick(random, 10)));
    for(auto& p : off.points)
      for(double& x : p)
        x = scale * x + offset;
    break;
  }
  case 10: { // squash along one axis (flat or nearly flat tube)
    const int axis = int(pick(random, 3));
    const double factor = std::pow(10.0, -double(pick(random, 17)));
    for(auto& p : off.points)
      p[axis] *= factor;
    break;
  }
  case 11: { // glue two vertices: every use of one becomes the other
    const long long a = (long long)vertex(), b = (long long)vertex();
    for(auto& f : off.faces)
      for(auto& i : f)
        if(i == a)
          i = b;
    break;
  }
  case 12: { // jitter every vertex a little
    const double amount = std::pow(10.0, -double(pick(random, 12)));
    std::normal_distribution<double> noise(0, amount);
    for(auto& p : off.points)
      for(double& x : p)
        x += noise(random);
    break;
  }
  default: { auto& f = off.faces[face()]; if(f.size() >= 3) std::rotate(f.begin(), f.begin() + 1, f.end()); break; }
  }
}

Bytes mutate(const std::vector<Bytes>& inputs, Random& random)
{
  Bytes s = inputs[pick(random, inputs.size())];
  const std::size_t rounds = 1 + pick(random, 4);
  for(std::size_t round = 0; round < rounds; ++round)
  {
    const std::size_t kind = pick(random, 10);
    if(kind <= 3)
    {
      Off off;
      if(parse_off(s, off))
      {
        mutate_off(off, random);
        s = write_off(off, pick(random, 2) ? 17 : 6);
        continue;
      }
    }
    switch(kind)
    {
    case 4: { // a number token becomes a hostile one
      const auto tokens = number_tokens(s);
      if(!tokens.empty())
      {
        const auto t = tokens[pick(random, tokens.size())];
        s.replace(t.first, t.second, hostile_numbers[pick(random, std::size(hostile_numbers))]);
      }
      break;
    }
    case 5: if(!s.empty()) s[pick(random, s.size())] ^= char(1u << pick(random, 8)); break;
    case 6: s.insert(s.begin() + pick(random, s.size() + 1), char(pick(random, 256))); break;
    case 7: if(!s.empty()) { const std::size_t at = pick(random, s.size()); s.erase(at, 1 + pick(random, std::min<std::size_t>(64, s.size() - at))); } break;
    case 8: if(!s.empty()) { const std::size_t at = pick(random, s.size()); s.insert(at, s.substr(at, 1 + pick(random, 64))); } break;
    default: { // splice: the head of this input and the tail of another, or truncate
      const Bytes& other = inputs[pick(random, inputs.size())];
      const std::size_t head = pick(random, s.size() + 1);
      s = s.substr(0, head) + (pick(random, 2) ? other.substr(pick(random, other.size() + 1)) : Bytes());
      break;
    }
    }
  }
  if(s.size() > 64 * 1024)
    s.resize(64 * 1024);
  return s;
}

} // namespace

int main(int argc, char** argv)
{
  std::uint64_t seed = 1;
  long long mutations = 0;
  double max_seconds = 1e9;
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if(a == "--mutations" && i + 1 < argc)
      mutations = std::strtoll(argv[++i], nullptr, 10);
    else if(a == "--max-seconds" && i + 1 < argc)
      max_seconds = std::strtod(argv[++i], nullptr);
    else
      collect(a, files);
  }
  if(files.empty())
  {
    std::fprintf(stderr, "usage: fuzz_tube_file_replay [--seed S] [--mutations N] [--max-seconds T] FILE_OR_FOLDER...\n");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&start]() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  std::vector<Bytes> inputs;
  for(const std::string& f : files)
  {
    inputs.push_back(read_bytes(f));
    std::printf("replay %s (%zu bytes)\n", f.c_str(), inputs.back().size());
    std::fflush(stdout);
    run(inputs.back());
  }
  std::printf("replayed %zu files in %.1f s\n", files.size(), elapsed());

  Random random(seed);
  long long done = 0;
  for(; done < mutations && elapsed() < max_seconds; ++done)
    run(mutate(inputs, random));
  std::printf("ran %lld mutations (seed %llu) in %.1f s in all: no findings\n", done,
              static_cast<unsigned long long>(seed), elapsed());
  std::remove("fuzz_last_input");
  return 0;
}
