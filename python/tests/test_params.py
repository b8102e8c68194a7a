"""ControllerParams from Python: names, bounds, get/set and a save/load round trip."""
import gaittune


def test_names_bounds_get_set(tmp_path, source_dir):
    names = gaittune.ControllerParams.names()
    assert "stance.k_roll" in names and "step.k_vx" in names
    p = gaittune.ControllerParams.load(str(source_dir / "problems" / "params" / "hand.yaml"))
    lo, hi = gaittune.ControllerParams.bounds("stance.k_roll")
    assert lo < p.get("stance.k_roll") < hi
    p.set("stance.k_roll", 0.5 * (lo + hi))
    assert p.get("stance.k_roll") == 0.5 * (lo + hi)
    path = tmp_path / "p.yaml"
    p.save(str(path))
    back = gaittune.ControllerParams.load(str(path))
    assert back == p
    assert back.to_dict() == p.to_dict() and len(back.to_dict()) == len(names)
    assert gaittune.ControllerParams() != p
