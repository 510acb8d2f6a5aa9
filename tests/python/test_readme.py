"""The README's Python session is a real one: its `>>>` lines, run again,
print what the README shows (doctest)."""
import doctest
import re

from conftest import SOURCE_DIR


def python_section():
    text = (SOURCE_DIR / "README.md").read_text()
    start = text.index("\n## Python\n")
    end = text.find("\n## ", start + 1)
    return text[start:end if end >= 0 else None]


def test_readme_python_session_runs_as_shown():
    blocks = re.findall(r"```pycon\n(.*?)```", python_section(), re.S)
    assert blocks, "no ```pycon session in the README's Python section"
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for i, block in enumerate(blocks):
        test = parser.get_doctest(block, {}, f"README Python session {i + 1}", "README.md", 0)
        assert test.examples
        runner.run(test)
    results = runner.summarize(verbose=False)
    assert results.attempted > 10 and results.failed == 0
