/*
 * The StarL grammar (LANGUAGE.md). Line structure is decided before the parser runs, by
 * LineTokens: a newline that ends a statement reaches the parser as NL, one that ends a
 * top-level item (the next line starts at column 1 with a name or a declaration keyword)
 * as ITEM_SEP, and a newline after a token that cannot end a statement (a binary operator,
 * ',', '(' or '[') not at all. Blank and comment-only lines never reach the parser.
 */
grammar Starl;

tokens { ITEM_SEP }

// ---- program structure --------------------------------------------------------------

program     : item* EOF ;

item        : declaration ITEM_SEP
            | sharedDecl ITEM_SEP
            | funDecl ITEM_SEP
            | blockDecl ITEM_SEP
            ;

declaration : name=ID COLON type (ASSIGN expr)? ;

sharedDecl  : kind=(SHAREDSW | SHAREDMW) name=ID (LBRACK index=ID? RBRACK)? COLON type (ASSIGN expr)? ;

funDecl     : FUN name=ID LPAREN (param (COMMA param)*)? RPAREN (COLON type)? NL body END ;

param       : name=ID COLON type ;

blockDecl   : ATOMIC? name=ID LPAREN RPAREN NL PRE expr NL EFF NL? effect ;

effect      : stmt (terminator stmt)* SEMI? ;

type        : name=ID (LBRACK RBRACK)*
            | ENUM LBRACE ID (COMMA ID)* RBRACE
            ;

// ---- statements ---------------------------------------------------------------------

body        : (stmt terminator)* ;

terminator  : SEMI NL? | NL ;

stmt        : ifStmt
            | FOR var=ID ASSIGN expr TO expr NL body END
            | FOREACH var=ID IN expr NL body END
            | WHILE expr NL body END
            | simple
            ;

ifStmt      : IF expr THEN ( NL body elseIfPart* elsePart? END
                           | inline (ELSE inline)? ) ;

elseIfPart  : ELSEIF expr THEN NL body ;

elsePart    : ELSE NL body ;

inline      : inlineStmt (SEMI inlineStmt)* ;

inlineStmt  : ifStmt | simple ;

simple      : declaration
            | sharedDecl
            | RETURN expr?
            | expr (op=(ASSIGN | PLUS_ASSIGN | MINUS_ASSIGN | STAR_ASSIGN | SLASH_ASSIGN) expr | op=(INC | DEC))?
            ;

// ---- expressions, tightest first ---------------------------------------------------
// One left-recursive rule (ANTLR turns it into precedence climbing): a name costs two
// parse-tree nodes, not one per precedence level.

expr        : primary                                               # atom
            | expr DOT name=ID (LPAREN args? RPAREN)?               # member
            | expr LBRACK expr RBRACK                               # index
            | op=(MINUS | BANG | NOT) expr                          # prefix
            | expr op=(STAR | SLASH | PERCENT) expr                 # multiplicative
            | expr op=(PLUS | MINUS) expr                           # additive
            | expr op=(LT | LE | GT | GE) expr                      # relational
            | expr op=(EQ | NE) expr                                # equality
            | expr op=(ANDAND | AND) expr                           # conjunction
            | expr op=(OROR | OR) expr                              # disjunction
            ;
primary     : INT_LIT
            | FLOAT_LIT
            | STRING_LIT
            | TRUE
            | FALSE
            | name=ID (LPAREN args? RPAREN)?
            | LPAREN expr RPAREN
            ;
args        : expr (COMMA expr)* ;

// ---- lexical rules ------------------------------------------------------------------

PRE      : 'pre' ;
EFF      : 'eff' ;
IF       : 'if' ;
THEN     : 'then' ;
ELSEIF   : 'elseif' ;
ELSE     : 'else' ;
END      : 'end' ;
FOR      : 'for' ;
FOREACH  : 'foreach' ;
IN       : 'in' ;
TO       : 'to' ;
WHILE    : 'while' ;
RETURN   : 'return' ;
FUN      : 'fun' ;
SHAREDSW : 'sharedsw' ;
SHAREDMW : 'sharedmw' ;
ATOMIC   : 'atomic' ;
TRUE     : 'true' ;
FALSE    : 'false' ;
ENUM     : 'enum' ;
AND      : 'and' ;
OR       : 'or' ;
NOT      : 'not' ;

ANDAND       : '&&' ;
OROR         : '||' ;
BANG         : '!' ;
EQ           : '==' ;
NE           : '!=' ;
LE           : '<=' ;
GE           : '>=' ;
LT           : '<' ;
GT           : '>' ;
PLUS_ASSIGN  : '+=' ;
MINUS_ASSIGN : '-=' ;
STAR_ASSIGN  : '*=' ;
SLASH_ASSIGN : '/=' ;
INC          : '++' ;
DEC          : '--' ;
PLUS         : '+' ;
MINUS        : '-' ;
STAR         : '*' ;
SLASH        : '/' ;
PERCENT      : '%' ;
ASSIGN       : '=' ;
LPAREN       : '(' ;
RPAREN       : ')' ;
LBRACK       : '[' ;
RBRACK       : ']' ;
LBRACE       : '{' ;
RBRACE       : '}' ;
COMMA        : ',' ;
SEMI         : ';' ;
COLON        : ':' ;
DOT          : '.' ;

FLOAT_LIT    : DIGITS '.' DIGITS EXPONENT? | DIGITS EXPONENT ;
INT_LIT      : DIGITS ;
// Any escape is lexed; the AST builder reports those that StarL does not have.
STRING_LIT   : '"' ( '\\' ~[\r\n] | ~["\\\r\n] )* '"' ;
UNTERMINATED_STRING : '"' ( '\\' ~[\r\n] | ~["\\\r\n] )* ;
ID           : [a-zA-Z_] [a-zA-Z_0-9]* ;

NL            : '\r'? '\n' | '\r' ;
WS            : [ \t\f]+ -> skip ;
LINE_COMMENT  : '//' ~[\r\n]* -> skip ;
// Reaches LineTokens on the hidden channel so that it can report a comment never closed.
BLOCK_COMMENT : '/*' .*? ( '*/' | EOF ) -> channel(HIDDEN) ;
BAD_CHAR      : . ;

fragment DIGITS   : [0-9]+ ;
fragment EXPONENT : [eE] [+-]? DIGITS ;
