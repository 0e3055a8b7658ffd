"""Generates the gRPC stubs from the service's proto while the package is built.

The proto is `proto/maip/v1/predictor.proto` of the repository this directory sits in, or
the copy an sdist carries in `proto/` (`MAIP_PROTO_DIR` names another root). The generated
modules form the `maip.v1` package (`maip/v1/predictor_pb2.py`, `…_pb2_grpc.py`, with `.pyi`
stubs and `py.typed`, so type checkers read them), as grpcio-tools lays out the proto's
package; `maip_client` wraps them.
"""

import os
from pathlib import Path

import shutil

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.command.sdist import sdist

HERE = Path(__file__).resolve().parent
PROTO_NAME = Path("maip") / "v1" / "predictor.proto"
# An sdist's own copy first, then the repository's.
PROTO_ROOT = Path(
    os.environ.get(
        "MAIP_PROTO_DIR",
        next(
            (
                r
                for r in (HERE / "proto", HERE.parent.parent / "proto")
                if (r / PROTO_NAME).exists()
            ),
            HERE.parent.parent / "proto",
        ),
    )
)
PROTO = PROTO_ROOT / PROTO_NAME


class SdistWithProto(sdist):
    """An sdist that builds anywhere: the proto goes in under `proto/`."""

    def make_release_tree(self, base_dir, files):
        super().make_release_tree(base_dir, files)
        if not PROTO.exists():
            raise SystemExit(f"{PROTO} is missing: build from the repository, or set MAIP_PROTO_DIR")
        target = Path(base_dir) / "proto" / PROTO_NAME
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(PROTO, target)


class BuildWithStubs(build_py):
    def run(self):
        super().run()
        from grpc_tools import protoc
        import grpc_tools

        if not PROTO.exists():
            raise SystemExit(f"{PROTO} is missing: build from the repository, or set MAIP_PROTO_DIR")
        out = Path(self.build_lib)
        include = Path(grpc_tools.__file__).parent / "_proto"
        code = protoc.main([
            "grpc_tools.protoc",
            f"-I{PROTO_ROOT}",
            f"-I{include}",
            f"--python_out={out}",
            f"--pyi_out={out}",
            f"--grpc_python_out={out}",
            str(PROTO),
        ])
        if code != 0:
            raise SystemExit(f"grpc_tools.protoc failed on {PROTO} ({code})")
        for pkg in (out / "maip", out / "maip" / "v1"):
            (pkg / "__init__.py").touch()
            (pkg / "py.typed").touch()


setup(cmdclass={"build_py": BuildWithStubs, "sdist": SdistWithProto})
