"""What grpcurl does with reflection, in Python: no proto file, no generated code.

    python client/python/reflect.py --addr 127.0.0.1:50051              # list services
    python client/python/reflect.py --addr 127.0.0.1:50051 \
        --call maip.v1.Predictor/GetModelInfo                           # call, JSON out

It asks the server's grpc.reflection.v1 service for the descriptors, builds the message
classes from them and calls the method with an empty request (or --data JSON).
"""

import argparse
import sys

import grpc
from google.protobuf import descriptor_pool, json_format, message_factory
from grpc_reflection.v1alpha.proto_reflection_descriptor_database import (
    ProtoReflectionDescriptorDatabase,
)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--addr", default="127.0.0.1:50051")
    p.add_argument("--call", help="Service/Method to call")
    p.add_argument("--data", default="{}", help="request as JSON")
    a = p.parse_args()

    with grpc.insecure_channel(a.addr) as channel:
        db = ProtoReflectionDescriptorDatabase(channel)
        if not a.call:
            for s in sorted(db.get_services()):
                print(s)
            return 0
        service_name, method_name = a.call.split("/")
        pool = descriptor_pool.DescriptorPool(db)
        method = pool.FindServiceByName(service_name).FindMethodByName(method_name)
        request_cls = message_factory.GetMessageClass(method.input_type)
        response_cls = message_factory.GetMessageClass(method.output_type)
        call = channel.unary_unary(
            f"/{service_name}/{method_name}",
            request_serializer=request_cls.SerializeToString,
            response_deserializer=response_cls.FromString,
        )
        try:
            response = call(json_format.Parse(a.data, request_cls()), timeout=5.0)
        except grpc.RpcError as e:
            print(f"{e.code().name}: {e.details()}", file=sys.stderr)
            return 1
        print(json_format.MessageToJson(response))
    return 0


if __name__ == "__main__":
    sys.exit(main())
