// The Python module foa._foa, re-exported by the package foa
// (python/foa/__init__.py; docs/python.md).
#include "bindings.h"
#include "foa/check.h"
#include "foa/input_error.h"

PYBIND11_MODULE(_foa, module) {
  namespace py = pybind11;
  module.doc() = "foa: assigning sensor pairs to targets (focus of attention)";
  py::register_exception_translator([](std::exception_ptr failure) {
    try {
      if (failure) std::rethrow_exception(failure);
    } catch (const foa::InputError& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    } catch (const foa::InvariantError& error) {
      PyErr_SetString(PyExc_RuntimeError, error.what());
    }
  });
  foa::python::BindArrays(module);
  foa::python::BindInstances(module);
  foa::python::BindSolve(module);
  foa::python::BindRegistries(module);
  foa::python::BindPythonMetric(module);
  foa::python::BindFilters(module);
  foa::python::BindPlanner(module);
}
