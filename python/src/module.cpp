// The extension module `ghostball._ghostball`; the package (python/ghostball/__init__.py)
// re-exports it under Pythonic names.
#include "bindings.h"

PYBIND11_MODULE(_ghostball, m) {
  m.doc() =
      "Ghostball's FastFiz-exact pool engine: table states, shots, the event simulator, noise "
      "and the 8- and 9-ball referee.";
  ghostball::python::bindTable(m);
  ghostball::python::bindSimulate(m);
  ghostball::python::bindGame(m);
  ghostball::python::bindPlayers(m);
  ghostball::python::bindAnalysis(m);
  ghostball::python::bindEval(m);
}
