// Dynamic plugin loading for the stock Gmsh 4.8.4 (Debian's /usr/bin/gmsh, libgmsh.so.4.8).
//
// Upstream compiles PluginManager::addPlugin with HAVE_DLOPEN undefined, so it only warns "No
// dynamic plugin loading on this platform". registerDefaultPlugins() calls addPlugin() for
// every *.so in $GMSHPLUGINSHOME through the PLT, so this library, loaded before libgmsh
// (LD_PRELOAD by the hexblocks-gmsh wrapper, ctypes.CDLL(..., RTLD_GLOBAL) before `import gmsh`,
// or linked before libgmsh), provides the definition that Gmsh then uses:
//   - resolve the bare file name against the directories of $GMSHPLUGINSHOME (':'-separated),
//   - dlopen it, dlsym GMSH_RegisterPlugin, insert the plugin into allPlugins.
//
// Second route, not depending on that PLT call: with HB_GMSH_LOADER_EAGER=1 a constructor
// loads every plugin of $GMSHPLUGINSHOME as soon as this library is loaded (before Gmsh is
// initialised, so silently); the later addPlugin() calls then find the plugins registered.
//
// Never install this library inside $GMSHPLUGINSHOME: Gmsh would try to load it as a plugin.
#include "GmshConfig.h"

#include <dirent.h>
#include <dlfcn.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "GmshMessage.h"
#include "Plugin.h"
#include "PluginManager.h"

namespace {

bool g_quiet = false;  // true while the constructor runs: Gmsh's messages are not set up yet

std::vector<std::string> pluginDirs()
{
  std::vector<std::string> dirs;
  const char *home = std::getenv("GMSHPLUGINSHOME");
  if(!home) return dirs;
  std::string s(home);
  std::size_t start = 0;
  while(start <= s.size()) {
    std::size_t end = s.find(':', start);
    if(end == std::string::npos) end = s.size();
    if(end > start) dirs.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return dirs;
}

bool isRegularFile(const std::string &path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// A name with a '/' is a path; a bare name is looked up in the $GMSHPLUGINSHOME directories.
std::string resolve(const std::string &fileName)
{
  if(fileName.find('/') != std::string::npos) return isRegularFile(fileName) ? fileName : "";
  for(const std::string &dir : pluginDirs()) {
    const std::string path = dir + "/" + fileName;
    if(isRegularFile(path)) return path;
  }
  return "";
}

void warn(const std::string &text)
{
  if(g_quiet)
    std::fprintf(stderr, "hexblocks_gmsh_loader: %s\n", text.c_str());
  else
    Msg::Warning("%s", text.c_str());
}

bool endsWith(const std::string &s, const char *suffix)
{
  const std::size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

}  // namespace

void PluginManager::addPlugin(const std::string &fileName)
{
  const std::string path = resolve(fileName);
  if(path.empty()) {
    warn("Plugin file '" + fileName + "' not found in $GMSHPLUGINSHOME");
    return;
  }
  if(!g_quiet) Msg::Info("Opening Plugin '%s'", path.c_str());
  dlerror();
  void *hlib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if(!hlib) {
    const char *err = dlerror();
    warn("Could not open '" + path + "' (dlerror = " + (err ? err : "?") + ")");
    return;
  }
  dlerror();
  void *sym = dlsym(hlib, "GMSH_RegisterPlugin");
  const char *err = dlerror();
  if(err || !sym) {
    warn("Symbol 'GMSH_RegisterPlugin' missing in '" + path + "' (dlerror = " +
         (err ? err : "null symbol") + ")");
    dlclose(hlib);
    return;
  }
  GMSH_Plugin *(*registerPlugin)() = nullptr;
  static_assert(sizeof(registerPlugin) == sizeof(sym), "function and data pointers differ");
  std::memcpy(&registerPlugin, &sym, sizeof(sym));

  GMSH_Plugin *p = nullptr;
  std::string name;
  try {
    p = registerPlugin();
    if(p) name = p->getName();
  } catch(...) {
    warn("GMSH_RegisterPlugin of '" + path + "' threw an exception");
    delete p;
    dlclose(hlib);
    return;
  }
  if(!p) {
    warn("GMSH_RegisterPlugin of '" + path + "' returned no plugin");
    dlclose(hlib);
    return;
  }

  auto it = allPlugins.find(name);
  if(it != allPlugins.end()) {
    // The same file again (constructor route, then Gmsh's scan) is expected: dlopen returned
    // the handle it already had. Another file with the same plugin name is a conflict.
    const bool sameFile = it->second && it->second->hlib == hlib;
    if(!sameFile) warn("Plugin '" + name + "' multiply defined ('" + path + "' ignored)");
    delete p;
    dlclose(hlib);  // drops only this dlopen's reference
    return;
  }
  p->hlib = hlib;
  allPlugins.insert(std::make_pair(name, p));
  if(!g_quiet) Msg::Info("Loaded Plugin '%s' (%s)", name.c_str(), p->getAuthor().c_str());
}

namespace {

__attribute__((constructor)) void hexblocksEagerLoad()
{
  const char *eager = std::getenv("HB_GMSH_LOADER_EAGER");
  if(!eager || std::strcmp(eager, "1") != 0) return;
  g_quiet = true;
  for(const std::string &dir : pluginDirs()) {
    DIR *dp = opendir(dir.c_str());
    if(!dp) continue;
    std::vector<std::string> files;
    while(dirent *e = readdir(dp)) {
      const std::string f = e->d_name;
      if(endsWith(f, ".so")) files.push_back(dir + "/" + f);
    }
    closedir(dp);
    for(const std::string &f : files) PluginManager::instance()->addPlugin(f);
  }
  g_quiet = false;
}

}  // namespace
