"""The manual's Python sessions are real ones: every ```pycon block of
README.md and docs/*.md, run again, prints what the page shows (doctest)."""
import doctest
import re

from conftest import SOURCE_DIR


def pages():
    return [SOURCE_DIR / "README.md"] + sorted((SOURCE_DIR / "docs").glob("*.md"))


def test_manual_python_sessions_run_as_shown():
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    sessions = 0
    for page in pages():
        name = str(page.relative_to(SOURCE_DIR))
        for i, block in enumerate(re.findall(r"```pycon\n(.*?)```", page.read_text(), re.S)):
            test = parser.get_doctest(block, {}, f"{name} Python session {i + 1}", name, 0)
            assert test.examples
            runner.run(test)
            sessions += 1
    assert sessions, "no ```pycon session in README.md or docs/ (docs/python.md has one)"
    results = runner.summarize(verbose=False)
    assert results.attempted > 10 and results.failed == 0
