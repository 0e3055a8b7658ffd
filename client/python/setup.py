"""Generates the gRPC stubs from the service's proto while the package is built.

The proto is `api/proto/maip/v1/predictor.proto` of the repository this directory sits in
(`MAIP_PROTO_DIR` names another root). The generated modules form the `maip.v1` package
(`maip/v1/predictor_pb2.py`, `…_pb2_grpc.py`), as grpcio-tools lays out the proto's package;
`maip_client` wraps them.
"""

import os
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
PROTO_ROOT = Path(os.environ.get("MAIP_PROTO_DIR", HERE.parent.parent / "api" / "proto"))
PROTO = PROTO_ROOT / "maip" / "v1" / "predictor.proto"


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


setup(cmdclass={"build_py": BuildWithStubs})
