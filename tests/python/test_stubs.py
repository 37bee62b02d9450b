"""The type stubs (python/versor/__init__.pyi) name what the module has: every public class,
function, method and property on both sides, and the same parameters in the same order."""
import ast
import inspect
import pathlib
import re

import versor

STUB = pathlib.Path(versor.__file__).with_name("__init__.pyi")


def stub_tree():
    tree = ast.parse(STUB.read_text())
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    return functions, classes


def parameters_of(node):
    return [a.arg for a in node.args.args + node.args.kwonlyargs if a.arg != "self"]


def bound_parameters(function):
    if inspect.isfunction(function):  # written in Python
        return [n for n in inspect.signature(function).parameters if n != "self" and not n.startswith("_")]
    # pybind11 writes the signature as the first line of the docstring: name(self: ..., a: ..., b: ...) -> ...
    first = function.__doc__.splitlines()[0]
    inside = first[first.index("(") + 1:first.rindex(")")]
    names = re.findall(r"(?:^|, )(\w+):", inside)
    return [n for n in names if n != "self"]


def test_every_public_name_of_the_module_is_in_the_stub_and_the_reverse():
    functions, classes = stub_tree()
    public = {n for n in versor.__all__ if n != "__version__"}
    assert public == set(functions) | set(classes)


def test_functions_and_methods_take_the_stubs_parameters():
    functions, classes = stub_tree()
    for name, node in functions.items():
        assert bound_parameters(getattr(versor, name)) == parameters_of(node), name
    for name, node in classes.items():
        cls = getattr(versor, name)
        members = {n.name: n for n in node.body if isinstance(n, ast.FunctionDef)}
        actual = {n for n, v in vars(cls).items() if not n.startswith("_") and (inspect.isroutine(v) or isinstance(v, property))}
        assert set(members) == actual, name
        for member, stub in members.items():
            value = vars(cls)[member]
            if isinstance(value, staticmethod):
                value = value.__func__
            if not isinstance(value, property):
                assert bound_parameters(value) == parameters_of(stub), "%s.%s" % (name, member)
