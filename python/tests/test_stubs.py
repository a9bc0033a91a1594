"""The type stubs (python/pickingdk.pyi) name what the module has, and nothing it lacks."""

import ast
import inspect
import pathlib

import pickingdk

STUBS = pathlib.Path(__file__).parents[1] / "pickingdk.pyi"
ALIASES = {"Path", "Pose", "Json", "_Studies", "__version__"}  # typing names, dunders


def _stub_names():
    tree = ast.parse(STUBS.read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} | {
                n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        if isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        if isinstance(node, ast.Assign):
            top.update(t.id for t in node.targets if isinstance(t, ast.Name))
    return top - ALIASES, members


def _public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_the_stubs_name_every_public_function_and_class():
    top, _ = _stub_names()
    assert top == _public(pickingdk)


def test_the_stubs_name_every_member_of_the_classes():
    _, members = _stub_names()
    for name in ("Frame", "Archive", "Service", "Runner", "Step", "ScriptCell", "Localization",
                 "Grasping", "Capture3D"):
        assert members[name] - {"__init__"} == _public(getattr(pickingdk, name)), name
    assert members["_Studies"] == _public(pickingdk.studies)
    for name, cls in pickingdk.error_classes.items():
        assert inspect.isclass(cls) and cls.__name__ in members
