#include <catch2/catch.hpp>

#include <dec/viewer/BitmapFont.h>
#include <dec/viewer/KeyBindings.h>

#include <set>
#include <string>

using namespace dec::viewer;

namespace {

std::string glyphBits(char c)
{
    std::string bits;
    for (int y = 0; y < font::kGlyphHeight; ++y)
        for (int x = 0; x < font::kGlyphWidth; ++x) bits += font::glyphPixel(c, x, y) ? '#' : '.';
    return bits;
}

bool usesDescender(char c)
{
    for (int y = 7; y < font::kGlyphHeight; ++y)
        for (int x = 0; x < font::kGlyphWidth; ++x)
            if (font::glyphPixel(c, x, y)) return true;
    return false;
}

}  // namespace

TEST_CASE("every printable character has its own glyph", "[viewer][font]")
{
    std::set<std::string> seen;
    for (char c = 33; c < 127; ++c) {
        const std::string bits = glyphBits(c);
        INFO("character '" << c << "'");
        CHECK(bits.find('#') != std::string::npos);
        CHECK(seen.insert(bits).second);
    }
    CHECK(glyphBits(' ').find('#') == std::string::npos);
    // Only these reach below the baseline.
    for (char c = 32; c < 127; ++c) CHECK(usesDescender(c) == (std::string(",gjpqy").find(c) != std::string::npos));
    // Anything else is a box, distinct from every glyph.
    CHECK(seen.count(glyphBits('\x01')) == 0);
    CHECK(font::glyphPixel('\x01', 0, 0));
}

TEST_CASE("text is measured in character cells", "[viewer][font]")
{
    CHECK(font::textWidth("ab\ncde") == 3 * font::kAdvance);
    CHECK(font::textWidth("") == 0);
    CHECK(font::lineCount("ab\ncde\n") == 3);
}

TEST_CASE("keys are named by the characters they type", "[viewer][keys]")
{
    CHECK(KeyBindings::chordForCharacter('s') == KeyChord{'S', false});
    CHECK(KeyBindings::chordForCharacter('S') == KeyChord{'S', true});
    CHECK(KeyBindings::chordForCharacter('3') == KeyChord{'3', false});
    CHECK(KeyBindings::chordForCharacter('[') == KeyChord{91, false});
    CHECK_FALSE(KeyBindings::chordForCharacter('\t').has_value());

    KeyBindings keys;
    int steps = 0, resets = 0;
    keys.add('s', "step", [&] { ++steps; });
    keys.add('S', "reset", [&] { ++resets; });
    keys.add({Key::Escape, false}, "escape", "hidden alias", [] {}, false);
    CHECK(keys.trigger({'S', false}));
    CHECK(keys.trigger({'S', true}));
    CHECK_FALSE(keys.trigger({'X', false}));
    CHECK(steps == 1);
    CHECK(resets == 1);
    keys.add('s', "step twice", [&] { steps += 2; });  // rebinding replaces
    keys.trigger({'S', false});
    CHECK(steps == 3);
    CHECK(keys.all().size() == 3);
    const std::string help = keys.helpText();
    CHECK(help.find("shift+s") != std::string::npos);
    CHECK(help.find("step twice") != std::string::npos);
    CHECK(help.find("hidden alias") == std::string::npos);
}
