#!/usr/bin/env python3
"""Self-test of tools/check-module-direction.py: a fake tree with one violation per rule must
report each of them (file:line, the include, the rule), and a clean tree must pass.
Run: python3 tests/tools/check_module_direction_test.py"""

import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "tools" / "check-module-direction.py"

# A tree that respects every rule: each allowed kind of include appears at least once.
CLEAN = {
    "geometry/mesh/mesh.h": ["<vector>"],
    "geometry/mesh/mesh.cpp": ['"geometry/mesh/mesh.h"', '"mesh.h"', "<Eigen/Core>"],
    "engine/core/error.h": ["<stdexcept>"],
    "engine/vulkan/shader.cpp": ['"engine/core/error.h"', '"shaders/shader_registry.h"'],
    "shaders/shader_registry.h": ["<span>"],
    "passes/a_pass.h": ['"engine/core/error.h"'],
    "passes/a_pass.cpp": ['"passes/a_pass.h"', '"engine/vulkan/shader.h"',
                          '"shaders/shader_registry.h"'],
    "passes/b_pass.h": ['"engine/core/error.h"'],
    "passes/frame/frame.h": ['"passes/a_pass.h"', '"passes/b_pass.h"', '"geometry/mesh/mesh.h"',
                             '"assets/tree.h"', '"engine/core/error.h"', '"shaders/shader_registry.h"'],
    "passes/frame/frame.cpp": ['"passes/frame/frame.h"', '"frame.h"'],
    "tools/app/commands.cpp": ['"passes/frame/frame.h"', '"geometry/mesh/mesh.h"', "<CLI/CLI.hpp>",
                               '"tools/app/commands.h"'],
    "tools/app/commands.h": ["<string>"],
    "python/module.cpp": ['"passes/frame/frame.h"', '"geometry/mesh/mesh.h"', '"python/bind.h"'],
    "python/bind.h": ['"engine/core/error.h"'],
    "examples/consumer.cpp": ['"passes/frame/frame.h"', '"assets/tree.h"'],
    "assets/tree.h": ['"engine/core/error.h"'],
    "assets/tree.cpp": ['"assets/tree.h"'],
    "tests/support/data.h": ["<string>"],
    "tests/tools/cli_test.cpp": ['"tests/support/data.h"', '"tools/app/commands.h"',
                                 '"../support/data.h"'],
}

# One (file, include, the rule's wording) per rule, the include being the file's only line.
VIOLATIONS = [
    ("geometry/io/read.cpp", '"engine/core/error.h"', "geometry/ may include only geometry/"),
    ("geometry/io/write.cpp", '"passes/a_pass.h"', "geometry/ may include only geometry/"),
    ("geometry/io/gltf.cpp", '"shaders/shader_registry.h"', "geometry/ may include only geometry/"),
    ("geometry/io/obj.cpp", '"python/bind.h"', "geometry/ may include only geometry/"),
    ("geometry/io/ply.cpp", '"../../tools/app/commands.h"', "geometry/ may include only geometry/"),
    ("engine/graph/graph.cpp", '"geometry/mesh/mesh.h"', "engine/ may include only"),
    ("engine/graph/graph.h", '"passes/a_pass.h"', "engine/ may include only"),
    ("engine/graph/dot.cpp", '"shaders/other.h"', "engine/ may include only"),
    ("engine/graph/plan.cpp", '"tools/app/commands.h"', "engine/ may include only"),
    ("passes/c_pass.cpp", '"passes/a_pass.h"', "passes never include each other"),
    ("passes/c_pass.h", '"passes/frame/frame.h"', "passes never include each other"),
    ("passes/d_pass.cpp", '"geometry/mesh/mesh.h"', "passes never include each other"),
    ("passes/e_pass.cpp", '"tools/app/commands.h"', "passes never include each other"),
    ("passes/helper.h", '"passes/b_pass.h"', "passes never include each other"),
    ("passes/frame/style.cpp", '"tools/app/commands.h"', "the frame library has no CLI code"),
    ("passes/frame/options.h", "<CLI/CLI.hpp>", "the frame library has no CLI code"),
    ("tools/app/bench.cpp", '"tests/support/data.h"', "tools/ may include anything but tests/"),
    ("python/tree.cpp", '"tools/app/commands.h"', "python/ may include"),
    ("examples/batch.cpp", '"tools/app/commands.h"', "examples/ may include"),
    ("assets/texture.cpp", '"geometry/mesh/mesh.h"', "assets/ may include nothing"),
    ("assets/demo.h", '"engine/vulkan/shader.h"', "assets/ may include nothing"),
    ("shaders/extra.h", '"tests/support/data.h"', "nothing outside tools/ and tests/"),
    ("passes/common/shared.h", '"tools/app/commands.h"', "nothing outside tools/ and tests/"),
]


def write_tree(root, files):
    for rel, includes in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        # A first line without an include, so the reported line numbers are not all 1.
        path.write_text("// fake\n" + "".join(f"#include {inc}\n" for inc in includes))


def run_check(root):
    return subprocess.run([sys.executable, str(SCRIPT), "--root", str(root)],
                          capture_output=True, text=True)


class CheckModuleDirectionTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = Path(self.tmp.name)
        write_tree(self.root, CLEAN)

    def tearDown(self):
        self.tmp.cleanup()

    def test_clean_tree_passes(self):
        result = run_check(self.root)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertEqual(result.stdout.strip(), f"module-direction: OK ({len(CLEAN)} files)")

    def test_each_violation_is_reported(self):
        write_tree(self.root, {rel: [inc] for rel, inc, _ in VIOLATIONS})
        result = run_check(self.root)
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        lines = result.stdout.splitlines()
        for rel, inc, rule in VIOLATIONS:
            with self.subTest(file=rel, include=inc):
                hits = [line for line in lines if line.startswith(f"{rel}:2: {inc}")]
                self.assertEqual(len(hits), 1, result.stdout)
                self.assertIn(rule, hits[0])
        # Nothing else: the clean files stay clean next to the bad ones.
        self.assertEqual(len(lines), len(VIOLATIONS) + 1, result.stdout)
        self.assertTrue(lines[-1].startswith(f"module-direction: FAILED ({len(VIOLATIONS)} "))

    def test_relative_include_is_resolved(self):
        write_tree(self.root, {"geometry/io/ply.cpp": ['"../../engine/core/error.h"']})
        result = run_check(self.root)
        self.assertIn('geometry/io/ply.cpp:2: "../../engine/core/error.h" (= engine/core/error.h)',
                      result.stdout)

    def test_commented_and_system_includes_are_ignored(self):
        write_tree(self.root, {"geometry/io/off.cpp": ["<vulkan/vulkan.h>"]})
        (self.root / "geometry/io/stl.cpp").write_text('// #include "engine/core/error.h"\n')
        self.assertEqual(run_check(self.root).returncode, 0)


if __name__ == "__main__":
    unittest.main()
