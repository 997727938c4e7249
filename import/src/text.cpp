// text.cpp -- text to toolpaths through FreeType: glyph outlines as they are stored (TrueType
// quadratics stay quadratic, CFF cubics stay cubic), contours joined by rapid pen-up moves.
#include <cmath>
#include <cstdio>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include "decas/formats/user_text.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/import/geometry.hpp"

namespace decas::import {
namespace {

// Strict UTF-8 (RFC 3629): overlong forms, surrogates and code points above U+10FFFF are
// errors, not characters. `origin` starts the message ("text: " or "JOB.json: text: ").
std::vector<char32_t> decode_utf8(const std::string& s, const std::string& origin) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const auto character = decode_utf8_at(s, i);
        if (!character) {
            std::string bytes;
            for (std::size_t k = i; k < s.size() && k < i + 4; ++k) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "%s%02x", k == i ? "" : " ", static_cast<unsigned char>(s[k]));
                bytes += hex;
            }
            throw InputError(origin + "invalid UTF-8 at byte " + std::to_string(i + 1) + " (bytes " + bytes + ")");
        }
        if (out.size() == kMaxTextLength)
            throw InputError(origin + "longer than " + std::to_string(kMaxTextLength) + " characters");
        out.push_back(character->code_point);
        i += character->length;
    }
    return out;
}

std::string describe(char32_t cp) {
    char buffer[32];
    if (cp >= 0x20 && cp < 0x7f)
        std::snprintf(buffer, sizeof buffer, "'%c' (U+%04X)", static_cast<char>(cp), static_cast<unsigned>(cp));
    else
        std::snprintf(buffer, sizeof buffer, "U+%04X", static_cast<unsigned>(cp));
    return buffer;
}

struct Decomposer {
    PathBuilder* builder;
    const TextOptions* options;
    double scale, pen_x, pen_y;
    std::string glyph;
    int contour = 0;
    DPoint contour_start;
    bool in_contour = false;

    DPoint at(const FT_Vector* v) const {
        DPoint p{options->x + (pen_x + static_cast<double>(v->x)) * scale,
                 options->y + (pen_y + static_cast<double>(v->y)) * scale};
        if (options->lift) p.push_back(0.0);
        return p;
    }
    std::string where() const { return "glyph " + glyph + " contour " + std::to_string(contour); }
    void close() {
        if (in_contour) builder->line_to(contour_start, false, std::nullopt, where());
        in_contour = false;
    }
    void move(const DPoint& p) {
        close();
        ++contour;
        if (!builder->has_position()) {
            builder->set_position(p);
        } else {
            const std::string note = "pen up before " + where();
            if (options->lift) {
                DPoint up = builder->position();
                up[2] = *options->lift;
                builder->line_to(up, true, std::nullopt, note);
                DPoint over = p;
                over[2] = *options->lift;
                builder->line_to(over, true, std::nullopt, note);
            }
            builder->line_to(p, true, std::nullopt, note);
        }
        contour_start = p;
        in_contour = true;
    }
};

int ft_move(const FT_Vector* to, void* user) {
    auto* d = static_cast<Decomposer*>(user);
    d->move(d->at(to));
    return 0;
}
int ft_line(const FT_Vector* to, void* user) {
    auto* d = static_cast<Decomposer*>(user);
    d->builder->line_to(d->at(to), false, std::nullopt, d->where());
    return 0;
}
int ft_conic(const FT_Vector* control, const FT_Vector* to, void* user) {
    auto* d = static_cast<Decomposer*>(user);
    d->builder->add({d->builder->position(), d->at(control), d->at(to)}, false, std::nullopt, d->where());
    return 0;
}
int ft_cubic(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    auto* d = static_cast<Decomposer*>(user);
    d->builder->add({d->builder->position(), d->at(c1), d->at(c2), d->at(to)}, false, std::nullopt, d->where());
    return 0;
}

struct FreeType {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    ~FreeType() {
        if (face) FT_Done_Face(face);
        if (library) FT_Done_FreeType(library);
    }
};

}  // namespace

Imported import_text(const TextOptions& options) {
    // Every message names the job file when the text comes from one.
    const std::string job = options.source.empty() ? std::string() : options.source + ": ";
    if (!(options.height > 0) || !std::isfinite(options.height))
        throw InputError(job + "text: --height must be a positive number (BLU per em)");
    if (options.lift && !(*options.lift > 0)) throw InputError(job + "text: --lift must be a positive number of BLU");
    if (options.text.empty()) throw InputError(job + "text: the text is empty");
    const auto text = decode_utf8(options.text, job + "text: ");
    FreeType ft;
    if (FT_Init_FreeType(&ft.library)) throw InternalError("FreeType could not be initialised");
    if (const FT_Error e = FT_New_Face(ft.library, options.font.c_str(), 0, &ft.face)) {
        ft.face = nullptr;
        throw InputError(job + options.font + ": cannot open font (" +
                         (e == FT_Err_Cannot_Open_Resource ? std::string("missing or unreadable file")
                                                           : "not a font FreeType can read, error " + std::to_string(e)) +
                         ")");
    }
    FT_Face face = ft.face;
    if (!FT_IS_SCALABLE(face)) throw InputError(job + options.font + ": not an outline font");
    const double scale = options.height / face->units_per_EM;
    std::vector<std::string> axes{"X", "Y"};
    if (options.lift) axes.push_back("Z");
    PathBuilder builder(axes, job + options.font, options.fraction_bits);
    Decomposer d{&builder, &options, scale, 0, 0, "", 0, {}, false};
    FT_Outline_Funcs funcs{};
    funcs.move_to = ft_move;
    funcs.line_to = ft_line;
    funcs.conic_to = ft_conic;
    funcs.cubic_to = ft_cubic;
    FT_UInt previous = 0;
    double line = 0;
    std::size_t done = 0;
    for (char32_t cp : text) {
        if (options.progress) options.progress(done++, text.size());
        if (cp == '\n') {
            d.pen_x = 0;
            line += 1;
            d.pen_y = -line * face->height * options.line_spacing;
            previous = 0;
            continue;
        }
        const FT_UInt index = FT_Get_Char_Index(face, cp);
        if (index == 0) throw InputError(job + options.font + ": the font has no glyph for " + describe(cp));
        if (previous && FT_HAS_KERNING(face)) {
            FT_Vector kern;
            if (!FT_Get_Kerning(face, previous, index, FT_KERNING_UNSCALED, &kern)) d.pen_x += kern.x;
        }
        if (FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_BITMAP | FT_LOAD_NO_HINTING))
            throw InputError(job + options.font + ": cannot load the glyph for " + describe(cp));
        if (face->glyph->format != FT_GLYPH_FORMAT_OUTLINE)
            throw InputError(job + options.font + ": the glyph for " + describe(cp) + " is not an outline");
        d.glyph = describe(cp);
        d.contour = 0;
        if (FT_Outline_Decompose(&face->glyph->outline, &funcs, &d))
            throw InputError(job + options.font + ": cannot decompose the glyph for " + describe(cp));
        d.close();
        d.pen_x += face->glyph->metrics.horiAdvance;
        previous = index;
    }
    if (builder.segment_count() == 0) throw InputError(job + "text: nothing to draw (only blanks?)");
    return builder.finish();
}

}  // namespace decas::import
