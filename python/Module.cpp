// The `pdamp` Python module: load a scenario (file or dict), override keys, run a point or a study, and get
// the results as Python objects and numpy arrays; read results files. docs/python.md shows it at work.
#include "core/Errors.h"
#include "python/Bindings.h"

PYBIND11_MODULE(pdamp, m) {
  m.doc() = "pdamp: DEM simulation and design of particle dampers (docs/python.md)";
  m.attr("__version__") = PDAMP_VERSION;
  // pdamp's errors keep their meaning: bad input is a ValueError naming file, line and key.
  pybind11::register_exception<pdamp::InputError>(m, "InputError", PyExc_ValueError);
  pybind11::register_exception<pdamp::NumericalError>(m, "NumericalError", PyExc_ArithmeticError);
  pdamp::python::bindScenario(m);
  pdamp::python::bindResults(m);
  pdamp::python::bindRun(m);
}
