"""The client's retries, without a server: `python -m unittest discover client/python/tests`."""

import unittest
from unittest import mock

import grpc

from maip_client import Client, MaipError


class FakeError(grpc.RpcError):
    def __init__(self, code, pushback_ms=None):
        self._code = code
        self._trailers = (("grpc-retry-pushback-ms", str(pushback_ms)),) if pushback_ms else ()

    def code(self):
        return self._code

    def details(self):
        return "fake"

    def trailing_metadata(self):
        return self._trailers


class Retries(unittest.TestCase):
    def setUp(self):
        self.client = Client("127.0.0.1:1", retries=2, backoff=0.001, max_backoff=0.002)

    def tearDown(self):
        self.client.close()

    def test_refusals_for_now_are_retried_after_the_servers_hint(self):
        calls = []

        def method(request, timeout, metadata):
            calls.append(request)
            if len(calls) < 3:
                raise FakeError(grpc.StatusCode.RESOURCE_EXHAUSTED, pushback_ms=20)
            return "answer"

        with mock.patch("time.sleep") as sleep:
            self.assertEqual(self.client._call(method, "req", None), "answer")
        self.assertEqual(len(calls), 3)
        self.assertEqual([c.args[0] for c in sleep.call_args_list], [0.02, 0.02])

    def test_a_limit_is_not_retried(self):
        # grpc's own "Received message larger than max" comes without the server's hint.
        calls = []

        def method(request, timeout, metadata):
            calls.append(request)
            raise FakeError(grpc.StatusCode.RESOURCE_EXHAUSTED)

        with self.assertRaises(MaipError) as e:
            self.client._call(method, "req", None)
        self.assertEqual(e.exception.code, grpc.StatusCode.RESOURCE_EXHAUSTED)
        self.assertEqual(len(calls), 1)

    def test_unreachable_is_retried(self):
        calls = []

        def method(request, timeout, metadata):
            calls.append(request)
            if len(calls) < 2:
                raise FakeError(grpc.StatusCode.UNAVAILABLE)
            return "answer"

        with mock.patch("time.sleep"):
            self.assertEqual(self.client._call(method, "req", None), "answer")
        self.assertEqual(len(calls), 2)

    def test_nothing_listening_is_not_ready(self):
        self.assertFalse(self.client.ready(timeout=0.2))

    def test_other_errors_raise_at_once_with_the_code(self):
        calls = []

        def method(request, timeout, metadata):
            calls.append(request)
            raise FakeError(grpc.StatusCode.INVALID_ARGUMENT)

        with self.assertRaises(MaipError) as e:
            self.client._call(method, "req", None)
        self.assertEqual(e.exception.code, grpc.StatusCode.INVALID_ARGUMENT)
        self.assertEqual(len(calls), 1)

    def test_the_tries_run_out(self):
        calls = []

        def method(request, timeout, metadata):
            calls.append(request)
            raise FakeError(grpc.StatusCode.UNAVAILABLE)

        with mock.patch("time.sleep"), self.assertRaises(MaipError) as e:
            self.client._call(method, "req", None)
        self.assertEqual(e.exception.code, grpc.StatusCode.UNAVAILABLE)
        self.assertEqual(len(calls), 3)


if __name__ == "__main__":
    unittest.main()
