"""Arithmetic expressions for the `[derived]` table, parsed and evaluated without `eval`.

A study file is data: it may come from anyone, so a derived value like
`r2 = "0.5 - dr_mm / 2000"` must not be able to run code. The expression is parsed with
Python's `ast` and only numbers, names, parentheses, unary +/- and the binary operators
+ - * / ** are accepted; everything else (calls, attributes, subscripts, comparisons) is
rejected when the study is loaded, not when a run is already under way. Dotted model
names such as `motor.a` are read as one name.
"""

from __future__ import annotations

import ast
import operator
from collections.abc import Mapping

_BINARY = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
}
_UNARY = {ast.UAdd: operator.pos, ast.USub: operator.neg}


class ExpressionError(ValueError):
    """The text is not an accepted expression, or evaluating it failed."""


class Expression:
    """A parsed expression: its source text, the names it reads, and a safe evaluator."""

    def __init__(self, text: str):
        if not isinstance(text, str):
            raise ExpressionError(f"expected a string expression, got {text!r}")
        try:
            tree = ast.parse(text.strip(), mode="eval")
        except SyntaxError as exc:
            raise ExpressionError(f"cannot parse {text!r}: {exc.msg}") from None
        self.text = text
        self._body = tree.body
        self.names = _check(self._body, text)

    def evaluate(self, values: Mapping[str, float]) -> float:
        """The expression's value with `values` for its names (all floats)."""
        try:
            result = _eval(self._body, values)
        except ZeroDivisionError:
            raise ExpressionError(f"{self.text!r}: division by zero") from None
        except OverflowError:
            raise ExpressionError(f"{self.text!r}: overflow") from None
        if isinstance(result, complex):
            raise ExpressionError(f"{self.text!r}: result is complex ({result})")
        return float(result)


def _check(node: ast.AST, text: str) -> frozenset[str]:
    """Reject every node outside the whitelist; return the names the expression reads."""
    if isinstance(node, ast.Constant):
        if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
            raise ExpressionError(f"{text!r}: only numbers are allowed, not {node.value!r}")
        return frozenset()
    if isinstance(node, (ast.Name, ast.Attribute)):
        return frozenset([_dotted(node, text)])
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        return _check(node.operand, text)
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        return _check(node.left, text) | _check(node.right, text)
    raise ExpressionError(
        f"{text!r}: {type(node).__name__} is not allowed "
        "(use numbers, names, parentheses and + - * / **)"
    )


def _eval(node: ast.AST, values: Mapping[str, float]) -> float:
    if isinstance(node, ast.Constant):
        return float(node.value)  # float, so 10**10**10 overflows instead of hanging
    if isinstance(node, (ast.Name, ast.Attribute)):
        return values[_dotted(node, "")]
    if isinstance(node, ast.UnaryOp):
        return _UNARY[type(node.op)](_eval(node.operand, values))
    return _BINARY[type(node.op)](_eval(node.left, values), _eval(node.right, values))


def _dotted(node: ast.AST, text: str) -> str:
    """`motor.a` parses as an attribute access; the study means the model variable's name."""
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        return f"{_dotted(node.value, text)}.{node.attr}"
    raise ExpressionError(f"{text!r}: {type(node).__name__} is not allowed in a name")
