// The retarget2d Python module: the same core the command line and the viewer use. Only calls the binders.
#include "types.h"

PYBIND11_MODULE(retarget2d, m) {
  m.doc() = "Move one 2D cartoon character the way another one moves (Asgharian and Ebrahimnezhad 2016).";
  retarget2d::python::bind_io(m);
  retarget2d::python::bind_transfer(m);
}
