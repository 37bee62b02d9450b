#pragma once
// Reading back the SVG `versor plot` writes: its elements in order with
// their attributes, and the object and panel groups each one lies in.
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace versor::test {

struct SvgElement {
    std::string tag;  ///< "polyline", "line", "rect", "text", "circle", "g"
    std::map<std::string, std::string> attributes;
    std::string text;    ///< of a <text>, as written (escaped)
    std::string object;  ///< data-name of the enclosing object group, as written (escaped)
    std::map<std::string, std::string> panel;  ///< the enclosing panel group's attributes
    std::map<std::string, std::string> box;    ///< the attributes of the panel's plot-box

    std::string operator[](const std::string& name) const {
        const auto it = attributes.find(name);
        return it == attributes.end() ? "" : it->second;
    }
    double number(const std::string& name) const { return std::stod((*this)[name]); }
    bool hasClass(const std::string& cls) const {
        const std::string all = " " + (*this)["class"] + " ";
        return all.find(" " + cls + " ") != std::string::npos;
    }
};

// Scanned by hand, not with std::regex: libstdc++'s regex recurses once a
// character, and a polyline of thousands of points overflows the stack.
inline std::map<std::string, std::string> attributesOf(const std::string& tagText) {
    std::map<std::string, std::string> out;
    for (std::size_t at = 0;;) {
        const std::size_t eq = tagText.find("=\"", at);
        if (eq == std::string::npos) break;
        std::size_t nameBegin = eq;
        while (nameBegin > at && tagText[nameBegin - 1] != ' ' && tagText[nameBegin - 1] != '\n') --nameBegin;
        const std::size_t close = tagText.find('"', eq + 2);
        if (close == std::string::npos) break;
        out[tagText.substr(nameBegin, eq - nameBegin)] = tagText.substr(eq + 2, close - eq - 2);
        at = close + 1;
    }
    return out;
}

/// Every element of the document but the <svg> root, in order. Group
/// openings come as "g"; closings update the context only.
inline std::vector<SvgElement> readSvg(const std::string& svg) {
    std::vector<SvgElement> out;
    std::vector<std::map<std::string, std::string>> groups;
    std::string object;
    std::map<std::string, std::string> panel, box;
    for (std::size_t open = svg.find('<'); open != std::string::npos; open = svg.find('<', open + 1)) {
        const std::size_t end = svg.find('>', open);
        if (end == std::string::npos) break;
        const bool isClosing = svg[open + 1] == '/';
        std::size_t nameEnd = open + 1 + (isClosing ? 1 : 0);
        while (nameEnd < end && svg[nameEnd] >= 'a' && svg[nameEnd] <= 'z') ++nameEnd;
        const std::string name = svg.substr(open + 1 + (isClosing ? 1 : 0), nameEnd - open - 1 - (isClosing ? 1 : 0));
        if (name.empty() || name == "svg" || name == "title") continue;
        const std::size_t tagEnd = end + 1;  // just past the '>'
        if (isClosing) {
            if (name == "g" && !groups.empty()) {
                const auto closing = groups.back();
                groups.pop_back();
                if (closing.count("class") && closing.at("class") == "panel") panel.clear(), box.clear();
                if (closing.count("class") && closing.at("class") == "object") object.clear();
            }
            continue;
        }
        SvgElement e;
        e.tag = name;
        e.attributes = attributesOf(svg.substr(nameEnd, end - nameEnd));
        if (name == "text") {
            const auto close = svg.find("</text>", tagEnd);
            e.text = svg.substr(tagEnd, close - tagEnd);
        }
        if (name == "g") {
            groups.push_back(e.attributes);
            if (e["class"] == "object") object = e["data-name"];
            if (e["class"] == "panel") panel = e.attributes;
        }
        if (name == "rect" && e["class"] == "plot-box") box = e.attributes;
        e.object = object;
        e.panel = panel;
        e.box = box;
        out.push_back(std::move(e));
    }
    return out;
}

/// The points of a polyline's "points" attribute.
inline std::vector<std::pair<double, double>> pointsOf(const SvgElement& polyline) {
    std::vector<std::pair<double, double>> out;
    static const std::regex point(R"re((-?[0-9.]+),(-?[0-9.]+))re");
    const std::string text = polyline["points"];
    for (std::sregex_iterator it(text.begin(), text.end(), point), end; it != end; ++it)
        out.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
    return out;
}

}  // namespace versor::test
