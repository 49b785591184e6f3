#!/usr/bin/env python3
"""The layering checker must fail on each kind of violation it exists for (so its green run on the
real tree means something): a link to the right, a peer link, a heavy dependency carried by a
portable library, an include without its link, and an unclassified library."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_layering as cl  # noqa: E402


def lib(dir_, links=(), includes=(), sources=()):
    return {"type": "STATIC_LIBRARY", "dir": dir_, "links": list(links),
            "public_includes": list(includes), "sources": list(sources)}


class LayeringChecks(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        root = self.tmp.name
        for d in ("core/include/bargepilot/core", "plant/include/bargepilot/plant",
                  "autopilot/include/bargepilot/autopilot", "autopilot/src"):
            os.makedirs(os.path.join(root, d))
        open(os.path.join(root, "core/include/bargepilot/core/frames.hpp"), "w").close()
        open(os.path.join(root, "plant/include/bargepilot/plant/vessel.hpp"), "w").close()
        with open(os.path.join(root, "autopilot/src/a.cpp"), "w") as f:
            f.write('#include "bargepilot/core/frames.hpp"\n')
        self.root = root
        self.graph = {
            "bargepilot_core": lib("core", includes=[os.path.join(root, "core/include")]),
            "bargepilot_plant": lib("plant", ["bargepilot_core"], [os.path.join(root, "plant/include")]),
            "bargepilot_autopilot": lib("autopilot", ["bargepilot_core"],
                                        [os.path.join(root, "autopilot/include")], ["src/a.cpp"]),
        }

    def tearDown(self):
        self.tmp.cleanup()

    def test_clean_graph_passes(self):
        self.assertEqual(cl.check(self.graph, self.root), [])

    def test_peer_link_fails(self):
        self.graph["bargepilot_autopilot"]["links"].append("bargepilot_plant")
        errors = cl.check(self.graph, self.root)
        self.assertTrue(any("bargepilot_autopilot (layer 3) links bargepilot_plant" in e for e in errors), errors)

    def test_link_to_the_right_fails(self):
        self.graph["bargepilot_core"]["links"].append("bargepilot_plant")
        self.assertTrue(any("bargepilot_core (layer 0) links" in e for e in cl.check(self.graph, self.root)))

    def test_heavy_dependency_through_a_link_fails(self):
        self.graph["bargepilot_core"]["links"].append("lcm")
        errors = cl.check(self.graph, self.root)
        self.assertTrue(any("bargepilot_autopilot carries lcm" in e for e in errors), errors)

    def test_include_without_link_fails(self):
        with open(os.path.join(self.root, "autopilot/src/a.cpp"), "a") as f:
            f.write('#include "bargepilot/plant/vessel.hpp"\n')
        errors = cl.check(self.graph, self.root)
        self.assertTrue(any("autopilot/src/a.cpp includes bargepilot/plant/vessel.hpp" in e for e in errors), errors)

    def test_process_carrying_the_simulator_fails(self):
        self.graph["bargepilot-autopilot"] = {"type": "EXECUTABLE", "dir": "autopilot/app",
                                              "links": ["bargepilot_autopilot", "bargepilot_planner"],
                                              "public_includes": [], "sources": []}
        errors = cl.check(self.graph, self.root)
        self.assertTrue(any("bargepilot-autopilot carries bargepilot_planner" in e for e in errors), errors)

    def test_unclassified_library_fails(self):
        self.graph["bargepilot_newthing"] = lib("newthing", ["bargepilot_core"])
        self.assertTrue(any("bargepilot_newthing (newthing) is in no layer" in e
                            for e in cl.check(self.graph, self.root)))


if __name__ == "__main__":
    unittest.main()
