"""The registry from Python: plugins, implementations and their schemas."""

import pickingdk


def test_the_build_trees_plugins_are_listed():
    names = {p["name"] for p in pickingdk.plugins()}
    assert {"capture_virtual", "localization_ppf", "localization_virtual"} <= names
    assert pickingdk.load_errors() == []
    for plugin in pickingdk.plugins():
        assert plugin["version"]
        assert plugin["library"].endswith(".so")
        assert plugin["implementations"]


def test_implementations_carry_their_schema():
    localizers = {i["name"]: i for i in pickingdk.implementations("localization")}
    assert "PPFLocalization" in localizers
    assert all(i["service"] == "localization" for i in localizers.values())
    schema = pickingdk.schema("localization", "VirtualLocalization")
    keys = {d["key"] for d in schema}
    assert {"position_noise", "miss_rate", "seed"} <= keys
    defaults = pickingdk.defaults("localization", "VirtualLocalization")
    assert defaults["miss_rate"] == 0.0
    assert "localization" in pickingdk.service_types()


def test_parameters_are_validated_with_dotted_paths():
    assert pickingdk.validate_params("localization", "VirtualLocalization", {"miss_rate": 0.5}) == []
    issues = pickingdk.validate_params("localization", "VirtualLocalization",
                                       {"miss_rate": 2, "no_such_key": 1})
    paths = {path for path, _ in issues}
    assert "localization.miss_rate" in paths
    assert "localization.no_such_key" in paths
