"""libm and the harmless parts of libc, as a library mapping (``LIBC``) for scripts.

* Output (``printf``, ``puts``, ``fprintf(stderr, ...)``...) goes to the import log
  (``ScriptContext.print``), one entry per completed line.
* ``rand``/``srand`` reproduce glibc's default generator (TYPE_3: an additive feedback
  generator r[i] = r[i-3] + r[i-31] seeded by a Park-Miller LCG, 310 outputs discarded),
  so a script drawing with ``rand()`` matches the reference program; the tests check it
  against gcc.
* ``malloc``/``calloc``/``realloc``/``free`` hand out blocks of one slot per byte (the
  element type is unknown at the call), at most ``MALLOC_LIMIT`` bytes at once and within
  the memory limit.
* ``time()`` and ``clock()`` return 0, so imports are reproducible.
* File, process, signal and environment functions raise "... is not allowed: scripts
  cannot touch files or processes".

The libraries need the running script's context and memory; ``Program.run`` installs them
for the running thread with ``begin_run``/``end_run``.
"""
from __future__ import annotations

import functools
import math
import re
import threading
from dataclasses import dataclass, field

from .interface import ScriptContext, ScriptError, ScriptExit
from .memory import FuncRef, MemoryBudget, Ptr, round_to_float32, int_div

MALLOC_LIMIT = 16 * 2**20
SLOT_BYTES = 8      # a malloc'd byte is one slot; each costs the interpreter 8 bytes
MAX_FIELD_WIDTH = 4096


@dataclass
class RunState:
    context: ScriptContext
    memory: MemoryBudget
    limits: object
    rand: "GlibcRandom" = None
    allocations: dict = field(default_factory=dict)      # id(block) -> bytes
    malloc_bytes: int = 0
    line: str = ""

    def __post_init__(self):
        self.rand = GlibcRandom()

    def write(self, text: str) -> None:
        self.line += text
        while "\n" in self.line:
            head, self.line = self.line.split("\n", 1)
            self.context.print(head)

    def flush(self) -> None:
        if self.line:
            self.context.print(self.line)
            self.line = ""


_local = threading.local()


def begin_run(state: RunState):
    previous = getattr(_local, "state", None)
    _local.state = state
    return previous


def end_run(previous) -> None:
    state = getattr(_local, "state", None)
    if state is not None:
        state.flush()
    _local.state = previous


def _state() -> RunState:
    state = getattr(_local, "state", None)
    if state is None:
        raise ScriptError("libc used outside a running script")
    return state


# ----- rand -----
class GlibcRandom:
    """glibc's random()/rand() with the default 128-byte state (TYPE_3, degree 31, separation 3)."""

    def __init__(self, seed: int = 1):
        self.seed(seed)

    def seed(self, seed: int) -> None:
        seed &= 0xFFFFFFFF
        if seed == 0:
            seed = 1
        word = seed - (1 << 32) if seed >= 1 << 31 else seed       # glibc keeps the state as int32
        state = [word]
        for _ in range(1, 31):
            hi = int_div(word, 127773, None)   # C division (truncating toward zero)
            lo = word - hi * 127773
            word = 16807 * lo - 2836 * hi
            if word < 0:
                word += 2147483647
            state.append(word)
        self.state = [s & 0xFFFFFFFF for s in state]
        self.front, self.rear = 3, 0
        for _ in range(310):
            self.next()

    def next(self) -> int:
        state = self.state
        value = (state[self.front] + state[self.rear]) & 0xFFFFFFFF
        state[self.front] = value
        self.front = (self.front + 1) % 31
        self.rear = (self.rear + 1) % 31
        return value >> 1


# ----- math -----
def _safe_math(name: str, function, *, float32: bool = False):
    def call(*args):
        try:
            result = function(*args)
        except (ValueError, OverflowError, ZeroDivisionError):
            result = _ieee(name, args)
        result = float(result)
        return round_to_float32(result) if float32 else result
    call.__name__ = name
    return call


# glibc's domain errors give x86's default NaN (sign bit set, printed "-nan") for these,
# a positive NaN for the others (checked against gcc in the language tests)
_NEGATIVE_NAN = {"sqrt", "log", "log2", "pow", "sin", "cos", "tan", "fmod"}


def _domain_nan(base: str) -> float:
    return -math.nan if base in _NEGATIVE_NAN else math.nan


def _ieee(name: str, args) -> float:
    """C's results where Python's math raises: poles, domain errors and overflow."""
    x = args[0]
    base = name[:-1] if name.endswith("f") and name[:-1] in _MATH else name
    if base in ("log", "log10", "log2"):
        return -math.inf if x == 0 else _domain_nan(base)
    if base == "pow":
        y = args[1]
        if x == 0 and y < 0:
            odd = float(y).is_integer() and int(y) % 2 == 1
            return math.copysign(math.inf, x) if odd else math.inf
        if x < 0 and not float(y).is_integer():
            return _domain_nan(base)
        odd = float(y).is_integer() and int(y) % 2 == 1
        magnitude = math.inf if abs(x) > 1 and y > 0 or abs(x) < 1 and y < 0 else 0.0
        return -magnitude if x < 0 and odd else magnitude
    if base in ("exp", "exp2", "cosh"):
        return math.inf if x > 0 or base == "cosh" else 0.0
    if base == "sinh":
        return math.copysign(math.inf, x)
    if base in ("floor", "ceil", "trunc", "round", "rint"):
        return x
    if base == "ldexp":
        return math.copysign(math.inf, x)
    if base == "hypot":
        return math.inf
    return _domain_nan(base)


def _integral(function):
    """floor/ceil/trunc/rint as C has them: a double, keeping the sign of a zero result."""
    def call(x):
        if not math.isfinite(x):
            return x
        return math.copysign(float(function(x)), x) if function(x) == 0 else float(function(x))
    return call


def _round_half_away(x: float) -> float:
    if not math.isfinite(x):
        return x
    r = float(math.trunc(x))
    if abs(x - r) >= 0.5:
        r += math.copysign(1.0, x)
    return math.copysign(r, x) if r == 0 else r


def _fmin(x, y):
    if x != x:
        return y
    if y != y:
        return x
    return min(x, y)


def _fmax(x, y):
    if x != x:
        return y
    if y != y:
        return x
    return max(x, y)


def _cbrt(x):
    return math.copysign(abs(x) ** (1.0 / 3.0), x) if math.isfinite(x) else x


_MATH = {
    "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin, "acos": math.acos,
    "atan": math.atan, "atan2": math.atan2, "sinh": math.sinh, "cosh": math.cosh, "tanh": math.tanh,
    "sqrt": math.sqrt, "cbrt": _cbrt, "pow": math.pow, "hypot": math.hypot, "exp": math.exp,
    "exp2": lambda x: math.pow(2.0, x), "log": math.log, "log10": math.log10, "log2": math.log2,
    "fabs": math.fabs, "floor": _integral(math.floor), "ceil": _integral(math.ceil),
    "round": _round_half_away, "trunc": _integral(math.trunc), "rint": _integral(round),
    "fmod": math.fmod, "fmin": _fmin, "fmax": _fmax, "copysign": math.copysign,
    "ldexp": lambda x, e: math.ldexp(x, int(e)),
}
_FLOAT_VARIANTS = ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt", "pow", "exp", "log", "log10",
                   "fabs", "floor", "ceil", "round", "trunc", "fmod", "fmin", "fmax", "hypot")


# ----- printf -----
_SPEC = re.compile(r"%([-+ #0]*)(\*|\d+)?(?:\.(\*|\d*))?(hh|h|ll|l|L|z|j|t|q)?(.)", re.S)
_LENGTH_BITS = {None: 32, "hh": 8, "h": 16, "l": 64, "ll": 64, "q": 64, "L": 64, "z": 64, "j": 64, "t": 64}


def _as_int(value) -> int:
    if isinstance(value, float):
        return int(value) if math.isfinite(value) else 0
    if value is None:
        return 0
    if isinstance(value, (Ptr, FuncRef)):
        return id(value) & 0xFFFFFFFF
    return int(value)


def format_c(fmt: str, args) -> str:
    """C printf formatting of ``fmt`` with the script's values ``args``."""
    out = []
    args = list(args)
    position = 0

    def take():
        nonlocal position
        if position >= len(args):
            raise ScriptError(f"printf format '{fmt[:40]}' needs more arguments than the {len(args)} given")
        value = args[position]
        position += 1
        return value

    index = 0
    while True:
        percent = fmt.find("%", index)
        if percent < 0:
            out.append(fmt[index:])
            break
        out.append(fmt[index:percent])
        match = _SPEC.match(fmt, percent)
        if not match:
            raise ScriptError(f"malformed printf conversion at the end of '{fmt[:40]}'")
        flags, width, precision, length, conversion = match.groups()
        index = match.end()
        if conversion == "%":
            out.append("%")
            continue
        if width == "*":
            width = str(_as_int(take()))
            if width.startswith("-"):
                flags += "-"
                width = width[1:]
        if precision == "*":
            p = _as_int(take())
            precision = str(p) if p >= 0 else None
        for number in (width, precision):
            if number and int(number) > MAX_FIELD_WIDTH:
                raise ScriptError(f"printf field width or precision {number} is too large")
        spec = "%" + flags + (width or "") + ("." + precision if precision is not None else "")
        value = take()
        bits = _LENGTH_BITS[length]
        if conversion in "di":
            v = _as_int(value) & ((1 << bits) - 1)
            if v >= 1 << (bits - 1):
                v -= 1 << bits
            out.append((spec + "d") % v)
        elif conversion in "uoxX":
            v = _as_int(value) & ((1 << bits) - 1)
            if conversion == "o" and "#" in flags:
                text = (spec.replace("#", "") + "o") % v
                out.append(text if text.lstrip().startswith("0") else text.replace(str(oct(v))[2:], "0" + oct(v)[2:], 1))
            else:
                if v == 0:
                    spec = spec.replace("#", "")       # C prints 0, not 0x0, for %#x of zero
                out.append((spec + ("d" if conversion == "u" else conversion)) % v)
        elif conversion in "eEfFgG":
            v = float(value) if value is not None else 0.0
            text = (spec + conversion) % v
            if v != v and math.copysign(1.0, v) < 0:      # glibc prints the sign of a NaN
                text = (spec.replace("+", "").replace(" ", "") + "s") % ("-" + ("NAN" if conversion.isupper() else "nan"))
            out.append(text)
        elif conversion in "aA":
            v = float(value) if value is not None else 0.0
            text = v.hex() if math.isfinite(v) else repr(v)
            out.append(text.upper() if conversion == "A" else text)
        elif conversion == "c":
            out.append((spec.replace("0", "") + "s") % chr(_as_int(value) & 0xFF))
        elif conversion == "s":
            text = "(null)" if value is None else _string_of(value)
            out.append((spec + "s") % text)
        elif conversion == "p":
            text = "(nil)" if value is None else f"0x{(id(getattr(value, 'mem', value)) & 0xFFFFFFFFFF):x}"
            out.append(((spec + "s") % text))
        elif conversion == "n":
            raise ScriptError("printf's %n is not supported")
        else:
            raise ScriptError(f"unknown printf conversion '%{conversion}'")
    return "".join(out)


def _string_of(value) -> str:
    if hasattr(value, "load_string"):   # a script pointer (``Ptr``) or a library's string
        return value.load_string()
    raise ScriptError(f"%s needs a char pointer, got {value!r}")


def _printf(fmt, *args):
    text = format_c(_string_of(_nonnull(fmt, "printf")), args)
    _state().write(text)
    return len(text.encode("latin-1", "replace"))


def _fprintf(stream, fmt, *args):
    _check_stream(stream, "fprintf")
    return _printf(fmt, *args)


def _check_stream(stream, name):
    if stream is None:
        raise ScriptError(f"{name} on a NULL FILE pointer")
    descriptor = stream.load(1)[0] if isinstance(stream, Ptr) else None
    if descriptor not in (1, 2):
        raise ScriptError(f"{name} may only write to stdout or stderr")


def _store_string(destination, text: str, limit: int | None = None) -> None:
    data = [b - 256 if b > 127 else b for b in text.encode("latin-1", "replace")]
    if limit is not None:
        if limit <= 0:
            return
        data = data[:limit - 1]
    _nonnull(destination, "the destination").store(data + [0])


def _sprintf(destination, fmt, *args):
    text = format_c(_string_of(_nonnull(fmt, "sprintf")), args)
    _store_string(destination, text)
    return len(text)


def _snprintf(destination, size, fmt, *args):
    text = format_c(_string_of(_nonnull(fmt, "snprintf")), args)
    if size > 0:
        _store_string(destination, text, int(size))
    return len(text)


def _puts(s):
    _state().write(_string_of(_nonnull(s, "puts")) + "\n")
    return 1


def _putchar(c):
    _state().write(chr(int(c) & 0xFF))
    return int(c) & 0xFF


def _fputs(s, stream):
    _check_stream(stream, "fputs")
    _state().write(_string_of(_nonnull(s, "fputs")))
    return 1


def _fputc(c, stream):
    _check_stream(stream, "fputc")
    return _putchar(c)


def _nonnull(pointer, what):
    if pointer is None:
        raise ScriptError(f"NULL pointer passed to {what}")
    return pointer


# ----- strings and memory -----
def _block(pointer, what) -> Ptr:
    if not isinstance(pointer, Ptr):
        raise ScriptError(f"{what} needs a pointer into script memory, got {pointer!r}")
    return pointer


def _slots(pointer: Ptr, nbytes: int) -> int:
    nbytes = int(nbytes)
    unit = pointer.unit or 1
    count = int(math.ceil(nbytes / unit))
    return count


def _strlen(s):
    return len(_string_of(_nonnull(s, "strlen")).encode("latin-1"))


def _strcpy(d, s):
    _store_string(d, _string_of(_nonnull(s, "strcpy")))
    return d


def _strncpy(d, s, n):
    data = _string_of(_nonnull(s, "strncpy")).encode("latin-1")[:int(n)]
    values = [b - 256 if b > 127 else b for b in data]
    values += [0] * (int(n) - len(values))
    _nonnull(d, "strncpy").store(values)
    return d


def _strcat(d, s):
    head = _string_of(_nonnull(d, "strcat"))
    _store_string(d, head + _string_of(_nonnull(s, "strcat")))
    return d


def _strncat(d, s, n):
    head = _string_of(_nonnull(d, "strncat"))
    _store_string(d, head + _string_of(_nonnull(s, "strncat"))[:int(n)])
    return d


def _cmp(a: bytes, b: bytes) -> int:
    return (a > b) - (a < b)


def _strcmp(a, b):
    return _cmp(_string_of(_nonnull(a, "strcmp")).encode("latin-1"), _string_of(_nonnull(b, "strcmp")).encode("latin-1"))


def _strncmp(a, b, n):
    return _cmp(_string_of(_nonnull(a, "strncmp")).encode("latin-1")[:int(n)],
                _string_of(_nonnull(b, "strncmp")).encode("latin-1")[:int(n)])


def _strchr(s, c):
    text = _string_of(_nonnull(s, "strchr")).encode("latin-1") + b"\0"
    i = text.find(bytes([int(c) & 0xFF]))
    return None if i < 0 else Ptr(s.mem, s.off + i, s.unit)


def _strrchr(s, c):
    text = _string_of(_nonnull(s, "strrchr")).encode("latin-1") + b"\0"
    i = text.rfind(bytes([int(c) & 0xFF]))
    return None if i < 0 else Ptr(s.mem, s.off + i, s.unit)


def _strstr(s, t):
    i = _string_of(_nonnull(s, "strstr")).find(_string_of(_nonnull(t, "strstr")))
    return None if i < 0 else Ptr(s.mem, s.off + i, s.unit)


def _memset(p, c, n):
    p = _block(_nonnull(p, "memset"), "memset")
    count = _slots(p, n)
    value = int(c) & 0xFF
    old = p.load(count)
    fill = []
    for slot in old:
        if isinstance(slot, float):
            fill.append(0.0 if value == 0 else _memset_float_error())
        elif isinstance(slot, int) or slot is None:
            fill.append(0 if value == 0 else (value if p.unit == 1 else _repeat_byte(value, p.unit)))
        else:
            fill.append(None if value == 0 else _memset_float_error())
    p.store(fill)
    return p


def _repeat_byte(value: int, unit) -> int:
    unit = int(unit)
    word = int.from_bytes(bytes([value]) * unit, "little")
    return word - (1 << (8 * unit)) if word >= 1 << (8 * unit - 1) else word


def _memset_float_error():
    raise ScriptError("memset with a non-zero byte over floating-point or pointer data is not supported")


def _memcpy(d, s, n):
    d, s = _block(_nonnull(d, "memcpy"), "memcpy"), _block(_nonnull(s, "memcpy"), "memcpy")
    d.store(s.load(_slots(s, n)))
    return d


def _memcmp(a, b, n):
    a, b = _block(_nonnull(a, "memcmp"), "memcmp"), _block(_nonnull(b, "memcmp"), "memcmp")
    x, y = a.load(_slots(a, n)), b.load(_slots(b, n))
    return (x > y) - (x < y)


def _malloc(size):
    return _allocate(int(size), zero=False)


def _calloc(n, size):
    return _allocate(int(n) * int(size), zero=True)


def _allocate(nbytes: int, zero: bool):
    state = _state()
    if nbytes < 0:
        raise ScriptError(f"malloc of a negative size ({nbytes})")
    if state.malloc_bytes + nbytes > MALLOC_LIMIT:
        raise ScriptError(f"malloc of {nbytes:,} bytes: the interpreter allows {MALLOC_LIMIT:,} bytes of "
                          "malloc'd memory at once (use arrays for more)")
    state.memory.charge(nbytes * SLOT_BYTES, state.context.position, "malloc")
    block = [0] * max(nbytes, 1)
    state.allocations[id(block)] = (nbytes, block)
    state.malloc_bytes += nbytes
    return Ptr(block, 0, 1)


def _free(p):
    if p is None:
        return None
    state = _state()
    if not isinstance(p, Ptr) or p.off != 0 or id(p.mem) not in state.allocations:
        raise ScriptError("free of a pointer that malloc did not return (or freed twice)")
    nbytes, _ = state.allocations.pop(id(p.mem))
    state.memory.release(nbytes * SLOT_BYTES)
    state.malloc_bytes -= nbytes
    return None


def _realloc(p, size):
    if p is None:
        return _malloc(size)
    old = p.mem[:]
    _free(p)
    new = _malloc(size)
    n = min(len(old), len(new.mem))
    new.mem[:n] = old[:n]
    return new


def _qsort(base, n, size, compare):
    base = _block(_nonnull(base, "qsort"), "qsort")
    n, size = int(n), int(size)
    if not callable(compare):
        raise ScriptError("qsort needs a comparison function")
    per = max(1, int(round(size / (base.unit or 1))))
    items = [base.load(n * per)[k * per:(k + 1) * per] for k in range(n)]

    def order(a, b):
        return int(compare(Ptr(a, 0, base.unit), Ptr(b, 0, base.unit)))

    items.sort(key=functools.cmp_to_key(order))
    base.store([slot for item in items for slot in item])


# ----- conversions -----
_NUMBER = re.compile(r"\s*([+-]?(?:\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?|inf(?:inity)?|nan))", re.I)
_INTEGER = re.compile(r"\s*([+-]?\d+)")


def _atof(s):
    match = _NUMBER.match(_string_of(_nonnull(s, "atof")))
    return float(match.group(1)) if match else 0.0


def _atoi(s):
    match = _INTEGER.match(_string_of(_nonnull(s, "atoi")))
    return int(match.group(1)) if match else 0


def _strtod(s, end):
    text = _string_of(_nonnull(s, "strtod"))
    match = _NUMBER.match(text)
    if end is not None:
        end.store([Ptr(s.mem, s.off + (match.end() if match else 0), s.unit)])
    return float(match.group(1)) if match else 0.0


def _strtol(s, end, base):
    text = _string_of(_nonnull(s, "strtol"))
    base = int(base)
    pattern = {16: r"\s*([+-]?(?:0[xX])?[0-9a-fA-F]+)", 8: r"\s*([+-]?[0-7]+)"}.get(base, r"\s*([+-]?\d+)")
    match = re.match(pattern, text)
    if end is not None:
        end.store([Ptr(s.mem, s.off + (match.end() if match else 0), s.unit)])
    if not match:
        return 0
    return int(match.group(1), base if base else 10)


def _exit(status):
    _state().flush()
    raise ScriptExit(int(status))


def _abort():
    raise ScriptError("the script called abort()")


def _assert_fail(expression, line):
    raise ScriptError(f"assertion failed: {_string_of(expression)}")


def _abs(x):
    x = int(x)
    return ((abs(x) + (1 << 31)) & 0xFFFFFFFF) - (1 << 31)


def _srand(seed):
    _state().rand.seed(int(seed))


def _rand():
    return _state().rand.next()


def _time(t):
    if t is not None:
        t.store([0])
    return 0


def _not_allowed(name: str):
    def refuse(*args):
        raise ScriptError(f"{name}() is not allowed: scripts cannot touch files or processes")
    refuse.__name__ = name
    return refuse


def _ignored(name: str, result=0):
    def ignore(*args):
        return result
    ignore.__name__ = name
    return ignore


_FORBIDDEN = ("fopen", "freopen", "fclose", "fread", "fwrite", "fgets", "fgetc", "getc", "getchar", "scanf",
              "fscanf", "sscanf", "remove", "rename", "popen", "pclose", "tmpfile", "fseek", "ftell", "system",
              "getenv", "execv", "execvp", "execl", "execlp", "fork", "unlink", "write", "read", "close",
              "signal", "raise", "atexit", "socket", "connect", "open")

LIBC: dict = {}
for _name, _function in _MATH.items():
    LIBC[_name] = _safe_math(_name, _function)
for _name in _FLOAT_VARIANTS:
    LIBC[_name + "f"] = _safe_math(_name + "f", _MATH[_name], float32=True)
LIBC.update({
    "printf": _printf, "fprintf": _fprintf, "sprintf": _sprintf, "snprintf": _snprintf, "puts": _puts,
    "putchar": _putchar, "fputs": _fputs, "fputc": _fputc, "putc": _fputc, "fflush": _ignored("fflush"),
    "strlen": _strlen, "strcpy": _strcpy, "strncpy": _strncpy, "strcat": _strcat, "strncat": _strncat,
    "strcmp": _strcmp, "strncmp": _strncmp, "strchr": _strchr, "strrchr": _strrchr, "strstr": _strstr,
    "memset": _memset, "memcpy": _memcpy, "memmove": _memcpy, "memcmp": _memcmp,
    "malloc": _malloc, "calloc": _calloc, "realloc": _realloc, "free": _free, "qsort": _qsort,
    "atoi": _atoi, "atol": _atoi, "atof": _atof, "strtod": _strtod, "strtol": _strtol,
    "exit": _exit, "abort": _abort, "abs": _abs, "labs": lambda x: abs(int(x)), "rand": _rand, "srand": _srand,
    "time": _time, "clock": _ignored("clock"), "usleep": _ignored("usleep"), "sleep": _ignored("sleep"),
    "__script_assert_fail": _assert_fail,
    "isalpha": lambda c: int(chr(int(c) & 0xFF).isalpha() and int(c) < 128),
    "isdigit": lambda c: int(48 <= int(c) <= 57), "isalnum": lambda c: int(chr(int(c) & 0xFF).isalnum() and int(c) < 128),
    "isspace": lambda c: int(int(c) in (9, 10, 11, 12, 13, 32)), "isupper": lambda c: int(65 <= int(c) <= 90),
    "islower": lambda c: int(97 <= int(c) <= 122), "isprint": lambda c: int(32 <= int(c) <= 126),
    "ispunct": lambda c: int(33 <= int(c) <= 126 and not chr(int(c)).isalnum()),
    "isxdigit": lambda c: int(chr(int(c) & 0xFF) in "0123456789abcdefABCDEF"),
    "toupper": lambda c: int(c) - 32 if 97 <= int(c) <= 122 else int(c),
    "tolower": lambda c: int(c) + 32 if 65 <= int(c) <= 90 else int(c),
})
for _name in _FORBIDDEN:
    LIBC[_name] = _not_allowed(_name)
