"""The text of a policy file (docs/policy-file.md) for the scripts that hand policies to laylearn."""


def policy_text(values):
    """A policy file holding `values`, a mapping {parameter: number}, each written exactly (repr)."""
    return "policy:\n" + "".join(f"  {k}: {float(v)!r}\n" for k, v in values.items())
