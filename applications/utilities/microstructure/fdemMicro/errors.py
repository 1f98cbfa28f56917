"""Bad input: one exception that names the argument, the value and what is
allowed, so that the command-line tools print it on stderr and exit 2."""
import sys


class InputError(ValueError):
    def __init__(self, argument, value, allowed):
        self.argument, self.value, self.allowed = argument, value, allowed
        super().__init__(f'argument {argument} = {value!r}: allowed {allowed}')


def check_porosity(argument, value):
    if not (0.0 <= value <= 0.6):
        raise InputError(argument, value, 'a porosity in [0, 0.6]')


def check_positive(argument, value):
    if not value > 0:
        raise InputError(argument, value, 'a positive number')


def check_grain_vs_element(argument, grain_size, element_size):
    """A grain narrower than two elements has no interior and its boundary
    cannot follow element edges."""
    if grain_size < 2.0*element_size:
        raise InputError(argument, grain_size,
                         f'a grain size of at least two elements '
                         f'(>= {2*element_size:.4g} m for element size {element_size:.4g} m)')


def run_cli(main):
    """Run a tool's main(); an InputError goes to stderr with exit status 2."""
    try:
        main()
    except InputError as e:
        print(f'error: {e}', file=sys.stderr)
        sys.exit(2)
