"""Lark's view of fxc's lexer, in a module of its own so that only a run that needs Lark (to
make the parse table, or to report a syntax error) imports it."""

from lark.lexer import Lexer


class TokenList(Lexer):
    """The tokens are made before parsing starts (fxc.syntax.lexer); Lark reads them as they are."""

    def __init__(self, lexer_conf):
        pass

    def lex(self, data):
        return iter(data)
