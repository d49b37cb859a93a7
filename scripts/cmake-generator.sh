# Sourced by the build scripts. cmake_generator DIR: the arguments that choose Ninja for a new
# build folder when ninja is installed (it starts a target's compiles before the libraries it
# links are built, which Make does not: a fresh build on 2 cores is faster by about a tenth).
# A folder already configured keeps the generator it has.
cmake_generator() {
  if [[ ! -f "$1/CMakeCache.txt" ]] && command -v ninja > /dev/null; then echo "-G Ninja"; fi
}
